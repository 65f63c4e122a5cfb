// @generated from models/train3.lag by railride's codegen — do not edit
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
        Some(d_k_cpl_z),
        Some(d_k_cpl_y),
        Some(d_c_cpl_z),
        Some(d_c_cpl_y),
        Some(d_l_end),
        Some(d_k_pad),
        Some(d_k_ballast),
        Some(d_k_subgrade),
        Some(d_c_pad),
        Some(d_c_ballast),
        Some(d_c_subgrade),
    ],
    info: ModelInfo {
        name: "train3",
        description: "Rake of three Rajdhani coaches with couplers",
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
                    name: "body_1",
                    description: "car body of coach 1 at the c.g.",
                    outputs: &[1, 0],
                },
                PlaceInfo {
                    name: "front_pivot_1",
                    description: "car body of coach 1 above the front bogie pivot",
                    outputs: &[3, 2],
                },
                PlaceInfo {
                    name: "rear_pivot_1",
                    description: "car body of coach 1 above the rear bogie pivot",
                    outputs: &[5, 4],
                },
                PlaceInfo {
                    name: "body_2",
                    description: "car body of coach 2 at the c.g.",
                    outputs: &[7, 6],
                },
                PlaceInfo {
                    name: "front_pivot_2",
                    description: "car body of coach 2 above the front bogie pivot",
                    outputs: &[9, 8],
                },
                PlaceInfo {
                    name: "rear_pivot_2",
                    description: "car body of coach 2 above the rear bogie pivot",
                    outputs: &[11, 10],
                },
                PlaceInfo {
                    name: "body_3",
                    description: "car body of coach 3 at the c.g.",
                    outputs: &[13, 12],
                },
                PlaceInfo {
                    name: "front_pivot_3",
                    description: "car body of coach 3 above the front bogie pivot",
                    outputs: &[15, 14],
                },
                PlaceInfo {
                    name: "rear_pivot_3",
                    description: "car body of coach 3 above the rear bogie pivot",
                    outputs: &[17, 16],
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
                name: "y1_1",
                description: "car body lateral displacement, coach 1",
                body: "car body of coach 1",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z1_1",
                description: "car body vertical displacement, coach 1",
                body: "car body of coach 1",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th1_1",
                description: "car body roll angle, coach 1",
                body: "car body of coach 1",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ph1_1",
                description: "car body pitch angle, coach 1",
                body: "car body of coach 1",
                motion: Motion::Pitch,
            },
            CoordinateInfo {
                name: "ps1_1",
                description: "car body yaw angle, coach 1",
                body: "car body of coach 1",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y2_1",
                description: "front bolster lateral displacement, coach 1",
                body: "front bolster of coach 1",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z2_1",
                description: "front bolster vertical displacement, coach 1",
                body: "front bolster of coach 1",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th2_1",
                description: "front bolster roll angle, coach 1",
                body: "front bolster of coach 1",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "y3_1",
                description: "rear bolster lateral displacement, coach 1",
                body: "rear bolster of coach 1",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z3_1",
                description: "rear bolster vertical displacement, coach 1",
                body: "rear bolster of coach 1",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th3_1",
                description: "rear bolster roll angle, coach 1",
                body: "rear bolster of coach 1",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "y4_1",
                description: "front bogie frame lateral displacement, coach 1",
                body: "front bogie frame of coach 1",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z4_1",
                description: "front bogie frame vertical displacement, coach 1",
                body: "front bogie frame of coach 1",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th4_1",
                description: "front bogie frame roll angle, coach 1",
                body: "front bogie frame of coach 1",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ph4_1",
                description: "front bogie frame pitch angle, coach 1",
                body: "front bogie frame of coach 1",
                motion: Motion::Pitch,
            },
            CoordinateInfo {
                name: "ps4_1",
                description: "front bogie frame yaw angle, coach 1",
                body: "front bogie frame of coach 1",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y5_1",
                description: "rear bogie frame lateral displacement, coach 1",
                body: "rear bogie frame of coach 1",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z5_1",
                description: "rear bogie frame vertical displacement, coach 1",
                body: "rear bogie frame of coach 1",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th5_1",
                description: "rear bogie frame roll angle, coach 1",
                body: "rear bogie frame of coach 1",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ph5_1",
                description: "rear bogie frame pitch angle, coach 1",
                body: "rear bogie frame of coach 1",
                motion: Motion::Pitch,
            },
            CoordinateInfo {
                name: "ps5_1",
                description: "rear bogie frame yaw angle, coach 1",
                body: "rear bogie frame of coach 1",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y6_1",
                description: "wheel axle 1 lateral displacement, coach 1",
                body: "wheel axle 1 of coach 1",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z6_1",
                description: "wheel axle 1 vertical displacement, coach 1",
                body: "wheel axle 1 of coach 1",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th6_1",
                description: "wheel axle 1 roll angle, coach 1",
                body: "wheel axle 1 of coach 1",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps6_1",
                description: "wheel axle 1 yaw angle, coach 1",
                body: "wheel axle 1 of coach 1",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y7_1",
                description: "wheel axle 2 lateral displacement, coach 1",
                body: "wheel axle 2 of coach 1",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z7_1",
                description: "wheel axle 2 vertical displacement, coach 1",
                body: "wheel axle 2 of coach 1",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th7_1",
                description: "wheel axle 2 roll angle, coach 1",
                body: "wheel axle 2 of coach 1",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps7_1",
                description: "wheel axle 2 yaw angle, coach 1",
                body: "wheel axle 2 of coach 1",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y8_1",
                description: "wheel axle 3 lateral displacement, coach 1",
                body: "wheel axle 3 of coach 1",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z8_1",
                description: "wheel axle 3 vertical displacement, coach 1",
                body: "wheel axle 3 of coach 1",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th8_1",
                description: "wheel axle 3 roll angle, coach 1",
                body: "wheel axle 3 of coach 1",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps8_1",
                description: "wheel axle 3 yaw angle, coach 1",
                body: "wheel axle 3 of coach 1",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y9_1",
                description: "wheel axle 4 lateral displacement, coach 1",
                body: "wheel axle 4 of coach 1",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z9_1",
                description: "wheel axle 4 vertical displacement, coach 1",
                body: "wheel axle 4 of coach 1",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th9_1",
                description: "wheel axle 4 roll angle, coach 1",
                body: "wheel axle 4 of coach 1",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps9_1",
                description: "wheel axle 4 yaw angle, coach 1",
                body: "wheel axle 4 of coach 1",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y1_2",
                description: "car body lateral displacement, coach 2",
                body: "car body of coach 2",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z1_2",
                description: "car body vertical displacement, coach 2",
                body: "car body of coach 2",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th1_2",
                description: "car body roll angle, coach 2",
                body: "car body of coach 2",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ph1_2",
                description: "car body pitch angle, coach 2",
                body: "car body of coach 2",
                motion: Motion::Pitch,
            },
            CoordinateInfo {
                name: "ps1_2",
                description: "car body yaw angle, coach 2",
                body: "car body of coach 2",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y2_2",
                description: "front bolster lateral displacement, coach 2",
                body: "front bolster of coach 2",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z2_2",
                description: "front bolster vertical displacement, coach 2",
                body: "front bolster of coach 2",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th2_2",
                description: "front bolster roll angle, coach 2",
                body: "front bolster of coach 2",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "y3_2",
                description: "rear bolster lateral displacement, coach 2",
                body: "rear bolster of coach 2",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z3_2",
                description: "rear bolster vertical displacement, coach 2",
                body: "rear bolster of coach 2",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th3_2",
                description: "rear bolster roll angle, coach 2",
                body: "rear bolster of coach 2",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "y4_2",
                description: "front bogie frame lateral displacement, coach 2",
                body: "front bogie frame of coach 2",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z4_2",
                description: "front bogie frame vertical displacement, coach 2",
                body: "front bogie frame of coach 2",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th4_2",
                description: "front bogie frame roll angle, coach 2",
                body: "front bogie frame of coach 2",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ph4_2",
                description: "front bogie frame pitch angle, coach 2",
                body: "front bogie frame of coach 2",
                motion: Motion::Pitch,
            },
            CoordinateInfo {
                name: "ps4_2",
                description: "front bogie frame yaw angle, coach 2",
                body: "front bogie frame of coach 2",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y5_2",
                description: "rear bogie frame lateral displacement, coach 2",
                body: "rear bogie frame of coach 2",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z5_2",
                description: "rear bogie frame vertical displacement, coach 2",
                body: "rear bogie frame of coach 2",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th5_2",
                description: "rear bogie frame roll angle, coach 2",
                body: "rear bogie frame of coach 2",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ph5_2",
                description: "rear bogie frame pitch angle, coach 2",
                body: "rear bogie frame of coach 2",
                motion: Motion::Pitch,
            },
            CoordinateInfo {
                name: "ps5_2",
                description: "rear bogie frame yaw angle, coach 2",
                body: "rear bogie frame of coach 2",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y6_2",
                description: "wheel axle 1 lateral displacement, coach 2",
                body: "wheel axle 1 of coach 2",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z6_2",
                description: "wheel axle 1 vertical displacement, coach 2",
                body: "wheel axle 1 of coach 2",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th6_2",
                description: "wheel axle 1 roll angle, coach 2",
                body: "wheel axle 1 of coach 2",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps6_2",
                description: "wheel axle 1 yaw angle, coach 2",
                body: "wheel axle 1 of coach 2",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y7_2",
                description: "wheel axle 2 lateral displacement, coach 2",
                body: "wheel axle 2 of coach 2",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z7_2",
                description: "wheel axle 2 vertical displacement, coach 2",
                body: "wheel axle 2 of coach 2",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th7_2",
                description: "wheel axle 2 roll angle, coach 2",
                body: "wheel axle 2 of coach 2",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps7_2",
                description: "wheel axle 2 yaw angle, coach 2",
                body: "wheel axle 2 of coach 2",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y8_2",
                description: "wheel axle 3 lateral displacement, coach 2",
                body: "wheel axle 3 of coach 2",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z8_2",
                description: "wheel axle 3 vertical displacement, coach 2",
                body: "wheel axle 3 of coach 2",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th8_2",
                description: "wheel axle 3 roll angle, coach 2",
                body: "wheel axle 3 of coach 2",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps8_2",
                description: "wheel axle 3 yaw angle, coach 2",
                body: "wheel axle 3 of coach 2",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y9_2",
                description: "wheel axle 4 lateral displacement, coach 2",
                body: "wheel axle 4 of coach 2",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z9_2",
                description: "wheel axle 4 vertical displacement, coach 2",
                body: "wheel axle 4 of coach 2",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th9_2",
                description: "wheel axle 4 roll angle, coach 2",
                body: "wheel axle 4 of coach 2",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps9_2",
                description: "wheel axle 4 yaw angle, coach 2",
                body: "wheel axle 4 of coach 2",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y1_3",
                description: "car body lateral displacement, coach 3",
                body: "car body of coach 3",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z1_3",
                description: "car body vertical displacement, coach 3",
                body: "car body of coach 3",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th1_3",
                description: "car body roll angle, coach 3",
                body: "car body of coach 3",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ph1_3",
                description: "car body pitch angle, coach 3",
                body: "car body of coach 3",
                motion: Motion::Pitch,
            },
            CoordinateInfo {
                name: "ps1_3",
                description: "car body yaw angle, coach 3",
                body: "car body of coach 3",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y2_3",
                description: "front bolster lateral displacement, coach 3",
                body: "front bolster of coach 3",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z2_3",
                description: "front bolster vertical displacement, coach 3",
                body: "front bolster of coach 3",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th2_3",
                description: "front bolster roll angle, coach 3",
                body: "front bolster of coach 3",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "y3_3",
                description: "rear bolster lateral displacement, coach 3",
                body: "rear bolster of coach 3",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z3_3",
                description: "rear bolster vertical displacement, coach 3",
                body: "rear bolster of coach 3",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th3_3",
                description: "rear bolster roll angle, coach 3",
                body: "rear bolster of coach 3",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "y4_3",
                description: "front bogie frame lateral displacement, coach 3",
                body: "front bogie frame of coach 3",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z4_3",
                description: "front bogie frame vertical displacement, coach 3",
                body: "front bogie frame of coach 3",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th4_3",
                description: "front bogie frame roll angle, coach 3",
                body: "front bogie frame of coach 3",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ph4_3",
                description: "front bogie frame pitch angle, coach 3",
                body: "front bogie frame of coach 3",
                motion: Motion::Pitch,
            },
            CoordinateInfo {
                name: "ps4_3",
                description: "front bogie frame yaw angle, coach 3",
                body: "front bogie frame of coach 3",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y5_3",
                description: "rear bogie frame lateral displacement, coach 3",
                body: "rear bogie frame of coach 3",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z5_3",
                description: "rear bogie frame vertical displacement, coach 3",
                body: "rear bogie frame of coach 3",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th5_3",
                description: "rear bogie frame roll angle, coach 3",
                body: "rear bogie frame of coach 3",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ph5_3",
                description: "rear bogie frame pitch angle, coach 3",
                body: "rear bogie frame of coach 3",
                motion: Motion::Pitch,
            },
            CoordinateInfo {
                name: "ps5_3",
                description: "rear bogie frame yaw angle, coach 3",
                body: "rear bogie frame of coach 3",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y6_3",
                description: "wheel axle 1 lateral displacement, coach 3",
                body: "wheel axle 1 of coach 3",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z6_3",
                description: "wheel axle 1 vertical displacement, coach 3",
                body: "wheel axle 1 of coach 3",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th6_3",
                description: "wheel axle 1 roll angle, coach 3",
                body: "wheel axle 1 of coach 3",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps6_3",
                description: "wheel axle 1 yaw angle, coach 3",
                body: "wheel axle 1 of coach 3",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y7_3",
                description: "wheel axle 2 lateral displacement, coach 3",
                body: "wheel axle 2 of coach 3",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z7_3",
                description: "wheel axle 2 vertical displacement, coach 3",
                body: "wheel axle 2 of coach 3",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th7_3",
                description: "wheel axle 2 roll angle, coach 3",
                body: "wheel axle 2 of coach 3",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps7_3",
                description: "wheel axle 2 yaw angle, coach 3",
                body: "wheel axle 2 of coach 3",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y8_3",
                description: "wheel axle 3 lateral displacement, coach 3",
                body: "wheel axle 3 of coach 3",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z8_3",
                description: "wheel axle 3 vertical displacement, coach 3",
                body: "wheel axle 3 of coach 3",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th8_3",
                description: "wheel axle 3 roll angle, coach 3",
                body: "wheel axle 3 of coach 3",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps8_3",
                description: "wheel axle 3 yaw angle, coach 3",
                body: "wheel axle 3 of coach 3",
                motion: Motion::Yaw,
            },
            CoordinateInfo {
                name: "y9_3",
                description: "wheel axle 4 lateral displacement, coach 3",
                body: "wheel axle 4 of coach 3",
                motion: Motion::Lateral,
            },
            CoordinateInfo {
                name: "z9_3",
                description: "wheel axle 4 vertical displacement, coach 3",
                body: "wheel axle 4 of coach 3",
                motion: Motion::Vertical,
            },
            CoordinateInfo {
                name: "th9_3",
                description: "wheel axle 4 roll angle, coach 3",
                body: "wheel axle 4 of coach 3",
                motion: Motion::Roll,
            },
            CoordinateInfo {
                name: "ps9_3",
                description: "wheel axle 4 yaw angle, coach 3",
                body: "wheel axle 4 of coach 3",
                motion: Motion::Yaw,
            },
        ],
        inputs: &[
            InputInfo {
                name: "zr1_left_1",
                description: "left rail vertical irregularity under axle 1 of coach 1",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr1_right_1",
                description: "right rail vertical irregularity under axle 1 of coach 1",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "zr2_left_1",
                description: "left rail vertical irregularity under axle 2 of coach 1",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr2_right_1",
                description: "right rail vertical irregularity under axle 2 of coach 1",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "zr3_left_1",
                description: "left rail vertical irregularity under axle 3 of coach 1",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr3_right_1",
                description: "right rail vertical irregularity under axle 3 of coach 1",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "zr4_left_1",
                description: "left rail vertical irregularity under axle 4 of coach 1",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr4_right_1",
                description: "right rail vertical irregularity under axle 4 of coach 1",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "yr1_1",
                description: "lateral track irregularity under axle 1 of coach 1",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "yr2_1",
                description: "lateral track irregularity under axle 2 of coach 1",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "yr3_1",
                description: "lateral track irregularity under axle 3 of coach 1",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "yr4_1",
                description: "lateral track irregularity under axle 4 of coach 1",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "zr1_left_2",
                description: "left rail vertical irregularity under axle 1 of coach 2",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr1_right_2",
                description: "right rail vertical irregularity under axle 1 of coach 2",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "zr2_left_2",
                description: "left rail vertical irregularity under axle 2 of coach 2",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr2_right_2",
                description: "right rail vertical irregularity under axle 2 of coach 2",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "zr3_left_2",
                description: "left rail vertical irregularity under axle 3 of coach 2",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr3_right_2",
                description: "right rail vertical irregularity under axle 3 of coach 2",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "zr4_left_2",
                description: "left rail vertical irregularity under axle 4 of coach 2",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr4_right_2",
                description: "right rail vertical irregularity under axle 4 of coach 2",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "yr1_2",
                description: "lateral track irregularity under axle 1 of coach 2",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "yr2_2",
                description: "lateral track irregularity under axle 2 of coach 2",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "yr3_2",
                description: "lateral track irregularity under axle 3 of coach 2",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "yr4_2",
                description: "lateral track irregularity under axle 4 of coach 2",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "zr1_left_3",
                description: "left rail vertical irregularity under axle 1 of coach 3",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr1_right_3",
                description: "right rail vertical irregularity under axle 1 of coach 3",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "zr2_left_3",
                description: "left rail vertical irregularity under axle 2 of coach 3",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr2_right_3",
                description: "right rail vertical irregularity under axle 2 of coach 3",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "zr3_left_3",
                description: "left rail vertical irregularity under axle 3 of coach 3",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr3_right_3",
                description: "right rail vertical irregularity under axle 3 of coach 3",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "zr4_left_3",
                description: "left rail vertical irregularity under axle 4 of coach 3",
                kind: TrackInput::VerticalLeft,
            },
            InputInfo {
                name: "zr4_right_3",
                description: "right rail vertical irregularity under axle 4 of coach 3",
                kind: TrackInput::VerticalRight,
            },
            InputInfo {
                name: "yr1_3",
                description: "lateral track irregularity under axle 1 of coach 3",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "yr2_3",
                description: "lateral track irregularity under axle 2 of coach 3",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "yr3_3",
                description: "lateral track irregularity under axle 3 of coach 3",
                kind: TrackInput::Lateral,
            },
            InputInfo {
                name: "yr4_3",
                description: "lateral track irregularity under axle 4 of coach 3",
                kind: TrackInput::Lateral,
            },
        ],
        outputs: &[
            OutputInfo {
                name: "body_vertical_1",
                description: "car body vertical displacement at the c.g., coach 1",
                direction: Direction::Vertical,
            },
            OutputInfo {
                name: "body_lateral_1",
                description: "car body lateral displacement at the c.g., coach 1",
                direction: Direction::Lateral,
            },
            OutputInfo {
                name: "front_pivot_vertical_1",
                description: "car body vertical displacement above the front bogie pivot, coach 1",
                direction: Direction::Vertical,
            },
            OutputInfo {
                name: "front_pivot_lateral_1",
                description: "car body lateral displacement above the front bogie pivot, coach 1",
                direction: Direction::Lateral,
            },
            OutputInfo {
                name: "rear_pivot_vertical_1",
                description: "car body vertical displacement above the rear bogie pivot, coach 1",
                direction: Direction::Vertical,
            },
            OutputInfo {
                name: "rear_pivot_lateral_1",
                description: "car body lateral displacement above the rear bogie pivot, coach 1",
                direction: Direction::Lateral,
            },
            OutputInfo {
                name: "body_vertical_2",
                description: "car body vertical displacement at the c.g., coach 2",
                direction: Direction::Vertical,
            },
            OutputInfo {
                name: "body_lateral_2",
                description: "car body lateral displacement at the c.g., coach 2",
                direction: Direction::Lateral,
            },
            OutputInfo {
                name: "front_pivot_vertical_2",
                description: "car body vertical displacement above the front bogie pivot, coach 2",
                direction: Direction::Vertical,
            },
            OutputInfo {
                name: "front_pivot_lateral_2",
                description: "car body lateral displacement above the front bogie pivot, coach 2",
                direction: Direction::Lateral,
            },
            OutputInfo {
                name: "rear_pivot_vertical_2",
                description: "car body vertical displacement above the rear bogie pivot, coach 2",
                direction: Direction::Vertical,
            },
            OutputInfo {
                name: "rear_pivot_lateral_2",
                description: "car body lateral displacement above the rear bogie pivot, coach 2",
                direction: Direction::Lateral,
            },
            OutputInfo {
                name: "body_vertical_3",
                description: "car body vertical displacement at the c.g., coach 3",
                direction: Direction::Vertical,
            },
            OutputInfo {
                name: "body_lateral_3",
                description: "car body lateral displacement at the c.g., coach 3",
                direction: Direction::Lateral,
            },
            OutputInfo {
                name: "front_pivot_vertical_3",
                description: "car body vertical displacement above the front bogie pivot, coach 3",
                direction: Direction::Vertical,
            },
            OutputInfo {
                name: "front_pivot_lateral_3",
                description: "car body lateral displacement above the front bogie pivot, coach 3",
                direction: Direction::Lateral,
            },
            OutputInfo {
                name: "rear_pivot_vertical_3",
                description: "car body vertical displacement above the rear bogie pivot, coach 3",
                direction: Direction::Vertical,
            },
            OutputInfo {
                name: "rear_pivot_lateral_3",
                description: "car body lateral displacement above the rear bogie pivot, coach 3",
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
            "M 37 37 m_c",
            "M 38 38 m_c",
            "M 39 39 i_cx",
            "M 40 40 i_cy",
            "M 41 41 i_cz",
            "M 42 42 m_b",
            "M 43 43 m_b",
            "M 44 44 i_bx",
            "M 45 45 m_b",
            "M 46 46 m_b",
            "M 47 47 i_bx",
            "M 48 48 m_bf",
            "M 49 49 m_bf",
            "M 50 50 i_bfx",
            "M 51 51 i_bfy",
            "M 52 52 i_bfz",
            "M 53 53 m_bf",
            "M 54 54 m_bf",
            "M 55 55 i_bfx",
            "M 56 56 i_bfy",
            "M 57 57 i_bfz",
            "M 58 58 m_w",
            "M 59 59 m_w",
            "M 60 60 i_wx",
            "M 61 61 i_wz",
            "M 62 62 m_w",
            "M 63 63 m_w",
            "M 64 64 i_wx",
            "M 65 65 i_wz",
            "M 66 66 m_w",
            "M 67 67 m_w",
            "M 68 68 i_wx",
            "M 69 69 i_wz",
            "M 70 70 m_w",
            "M 71 71 m_w",
            "M 72 72 i_wx",
            "M 73 73 i_wz",
            "M 74 74 m_c",
            "M 75 75 m_c",
            "M 76 76 i_cx",
            "M 77 77 i_cy",
            "M 78 78 i_cz",
            "M 79 79 m_b",
            "M 80 80 m_b",
            "M 81 81 i_bx",
            "M 82 82 m_b",
            "M 83 83 m_b",
            "M 84 84 i_bx",
            "M 85 85 m_bf",
            "M 86 86 m_bf",
            "M 87 87 i_bfx",
            "M 88 88 i_bfy",
            "M 89 89 i_bfz",
            "M 90 90 m_bf",
            "M 91 91 m_bf",
            "M 92 92 i_bfx",
            "M 93 93 i_bfy",
            "M 94 94 i_bfz",
            "M 95 95 m_w",
            "M 96 96 m_w",
            "M 97 97 i_wx",
            "M 98 98 i_wz",
            "M 99 99 m_w",
            "M 100 100 m_w",
            "M 101 101 i_wx",
            "M 102 102 i_wz",
            "M 103 103 m_w",
            "M 104 104 m_w",
            "M 105 105 i_wx",
            "M 106 106 i_wz",
            "M 107 107 m_w",
            "M 108 108 m_w",
            "M 109 109 i_wx",
            "M 110 110 i_wz",
            "C 0 0 c_cpl_y + 4*c_cb_y",
            "C 0 2 4*c_cb_y*z12",
            "C 0 4 -c_cpl_y*l_end",
            "C 0 5 -2*c_cb_y",
            "C 0 8 -2*c_cb_y",
            "C 0 37 -c_cpl_y",
            "C 0 41 -c_cpl_y*l_end",
            "C 1 1 c_cpl_z + 4*c_cb_z",
            "C 1 3 c_cpl_z*l_end",
            "C 1 6 -2*c_cb_z",
            "C 1 9 -2*c_cb_z",
            "C 1 38 -c_cpl_z",
            "C 1 40 c_cpl_z*l_end",
            "C 2 0 4*c_cb_y*z12",
            "C 2 2 4*c_cb_z*t_c^2 + 4*c_cb_y*z12^2",
            "C 2 5 -2*c_cb_y*z12",
            "C 2 7 -2*c_cb_z*t_c^2",
            "C 2 8 -2*c_cb_y*z12",
            "C 2 10 -2*c_cb_z*t_c^2",
            "C 3 1 c_cpl_z*l_end",
            "C 3 3 4*c_cb_z*x12^2 + c_cpl_z*l_end^2",
            "C 3 6 2*c_cb_z*x12",
            "C 3 9 -2*c_cb_z*x12",
            "C 3 38 -c_cpl_z*l_end",
            "C 3 40 c_cpl_z*l_end^2",
            "C 4 0 -c_cpl_y*l_end",
            "C 4 4 4*c_cb_y*x12^2 + c_cpl_y*l_end^2",
            "C 4 5 -2*c_cb_y*x12",
            "C 4 8 2*c_cb_y*x12",
            "C 4 37 c_cpl_y*l_end",
            "C 4 41 c_cpl_y*l_end^2",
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
            "C 37 0 -c_cpl_y",
            "C 37 4 c_cpl_y*l_end",
            "C 37 37 2*c_cpl_y + 4*c_cb_y",
            "C 37 39 4*c_cb_y*z12",
            "C 37 42 -2*c_cb_y",
            "C 37 45 -2*c_cb_y",
            "C 37 74 -c_cpl_y",
            "C 37 78 -c_cpl_y*l_end",
            "C 38 1 -c_cpl_z",
            "C 38 3 -c_cpl_z*l_end",
            "C 38 38 2*c_cpl_z + 4*c_cb_z",
            "C 38 43 -2*c_cb_z",
            "C 38 46 -2*c_cb_z",
            "C 38 75 -c_cpl_z",
            "C 38 77 c_cpl_z*l_end",
            "C 39 37 4*c_cb_y*z12",
            "C 39 39 4*c_cb_z*t_c^2 + 4*c_cb_y*z12^2",
            "C 39 42 -2*c_cb_y*z12",
            "C 39 44 -2*c_cb_z*t_c^2",
            "C 39 45 -2*c_cb_y*z12",
            "C 39 47 -2*c_cb_z*t_c^2",
            "C 40 1 c_cpl_z*l_end",
            "C 40 3 c_cpl_z*l_end^2",
            "C 40 40 2*c_cpl_z*l_end^2 + 4*c_cb_z*x12^2",
            "C 40 43 2*c_cb_z*x12",
            "C 40 46 -2*c_cb_z*x12",
            "C 40 75 -c_cpl_z*l_end",
            "C 40 77 c_cpl_z*l_end^2",
            "C 41 0 -c_cpl_y*l_end",
            "C 41 4 c_cpl_y*l_end^2",
            "C 41 41 2*c_cpl_y*l_end^2 + 4*c_cb_y*x12^2",
            "C 41 42 -2*c_cb_y*x12",
            "C 41 45 2*c_cb_y*x12",
            "C 41 74 c_cpl_y*l_end",
            "C 41 78 c_cpl_y*l_end^2",
            "C 42 37 -2*c_cb_y",
            "C 42 39 -2*c_cb_y*z12",
            "C 42 41 -2*c_cb_y*x12",
            "C 42 42 2*c_cb_y + 2*c_bbf_y",
            "C 42 48 -2*c_bbf_y",
            "C 42 50 2*c_bbf_y*z24",
            "C 43 38 -2*c_cb_z",
            "C 43 40 2*c_cb_z*x12",
            "C 43 43 2*c_cb_z + 2*c_bbf_z",
            "C 43 49 -2*c_bbf_z",
            "C 44 39 -2*c_cb_z*t_c^2",
            "C 44 44 2*c_cb_z*t_c^2 + 2*c_bbf_z*t_b^2",
            "C 44 50 -2*c_bbf_z*t_b^2",
            "C 45 37 -2*c_cb_y",
            "C 45 39 -2*c_cb_y*z12",
            "C 45 41 2*c_cb_y*x12",
            "C 45 45 2*c_cb_y + 2*c_bbf_y",
            "C 45 53 -2*c_bbf_y",
            "C 45 55 2*c_bbf_y*z24",
            "C 46 38 -2*c_cb_z",
            "C 46 40 -2*c_cb_z*x12",
            "C 46 46 2*c_cb_z + 2*c_bbf_z",
            "C 46 54 -2*c_bbf_z",
            "C 47 39 -2*c_cb_z*t_c^2",
            "C 47 47 2*c_cb_z*t_c^2 + 2*c_bbf_z*t_b^2",
            "C 47 55 -2*c_bbf_z*t_b^2",
            "C 48 42 -2*c_bbf_y",
            "C 48 48 2*c_bbf_y + 4*c_bfwa_y",
            "C 48 50 -2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            "C 48 58 -2*c_bfwa_y",
            "C 48 62 -2*c_bfwa_y",
            "C 49 43 -2*c_bbf_z",
            "C 49 49 2*c_bbf_z + 8*c_bfwa_z",
            "C 49 59 -4*c_bfwa_z",
            "C 49 63 -4*c_bfwa_z",
            "C 50 42 2*c_bbf_y*z24",
            "C 50 44 -2*c_bbf_z*t_b^2",
            "C 50 48 -2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            "C 50 50 2*c_bbf_z*t_b^2 + 2*c_bbf_y*z24^2 + 4*c_bfwa_y*z46^2 + 8*c_bfwa_z*t_w^2",
            "C 50 58 -2*c_bfwa_y*z46",
            "C 50 60 -4*c_bfwa_z*t_w^2",
            "C 50 62 -2*c_bfwa_y*z46",
            "C 50 64 -4*c_bfwa_z*t_w^2",
            "C 51 51 8*c_bfwa_z*x46^2 + 8*c_bfwa_z*l_a^2",
            "C 51 59 4*c_bfwa_z*x46",
            "C 51 63 -4*c_bfwa_z*x46",
            "C 52 52 4*c_bfwa_y*x46^2",
            "C 52 58 -2*c_bfwa_y*x46",
            "C 52 62 2*c_bfwa_y*x46",
            "C 53 45 -2*c_bbf_y",
            "C 53 53 2*c_bbf_y + 4*c_bfwa_y",
            "C 53 55 -2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            "C 53 66 -2*c_bfwa_y",
            "C 53 70 -2*c_bfwa_y",
            "C 54 46 -2*c_bbf_z",
            "C 54 54 2*c_bbf_z + 8*c_bfwa_z",
            "C 54 67 -4*c_bfwa_z",
            "C 54 71 -4*c_bfwa_z",
            "C 55 45 2*c_bbf_y*z24",
            "C 55 47 -2*c_bbf_z*t_b^2",
            "C 55 53 -2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            "C 55 55 2*c_bbf_z*t_b^2 + 2*c_bbf_y*z24^2 + 4*c_bfwa_y*z46^2 + 8*c_bfwa_z*t_w^2",
            "C 55 66 -2*c_bfwa_y*z46",
            "C 55 68 -4*c_bfwa_z*t_w^2",
            "C 55 70 -2*c_bfwa_y*z46",
            "C 55 72 -4*c_bfwa_z*t_w^2",
            "C 56 56 8*c_bfwa_z*x46^2 + 8*c_bfwa_z*l_a^2",
            "C 56 67 4*c_bfwa_z*x46",
            "C 56 71 -4*c_bfwa_z*x46",
            "C 57 57 4*c_bfwa_y*x46^2",
            "C 57 66 -2*c_bfwa_y*x46",
            "C 57 70 2*c_bfwa_y*x46",
            "C 58 48 -2*c_bfwa_y",
            "C 58 50 -2*c_bfwa_y*z46",
            "C 58 52 -2*c_bfwa_y*x46",
            "C 58 58 2*c_bfwa_y + 2*f11/speed",
            "C 58 61 2*f12/speed",
            "C 59 49 -4*c_bfwa_z",
            "C 59 51 4*c_bfwa_z*x46",
            "C 59 59 2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            "C 60 50 -4*c_bfwa_z*t_w^2",
            "C 60 60 2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            "C 60 61 -i_wy*speed/r0",
            "C 61 58 -2*f12/speed",
            "C 61 60 i_wy*speed/r0",
            "C 61 61 2*f22/speed + 2*f33*a^2/speed",
            "C 62 48 -2*c_bfwa_y",
            "C 62 50 -2*c_bfwa_y*z46",
            "C 62 52 2*c_bfwa_y*x46",
            "C 62 62 2*c_bfwa_y + 2*f11/speed",
            "C 62 65 2*f12/speed",
            "C 63 49 -4*c_bfwa_z",
            "C 63 51 -4*c_bfwa_z*x46",
            "C 63 63 2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            "C 64 50 -4*c_bfwa_z*t_w^2",
            "C 64 64 2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            "C 64 65 -i_wy*speed/r0",
            "C 65 62 -2*f12/speed",
            "C 65 64 i_wy*speed/r0",
            "C 65 65 2*f22/speed + 2*f33*a^2/speed",
            "C 66 53 -2*c_bfwa_y",
            "C 66 55 -2*c_bfwa_y*z46",
            "C 66 57 -2*c_bfwa_y*x46",
            "C 66 66 2*c_bfwa_y + 2*f11/speed",
            "C 66 69 2*f12/speed",
            "C 67 54 -4*c_bfwa_z",
            "C 67 56 4*c_bfwa_z*x46",
            "C 67 67 2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            "C 68 55 -4*c_bfwa_z*t_w^2",
            "C 68 68 2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            "C 68 69 -i_wy*speed/r0",
            "C 69 66 -2*f12/speed",
            "C 69 68 i_wy*speed/r0",
            "C 69 69 2*f22/speed + 2*f33*a^2/speed",
            "C 70 53 -2*c_bfwa_y",
            "C 70 55 -2*c_bfwa_y*z46",
            "C 70 57 2*c_bfwa_y*x46",
            "C 70 70 2*c_bfwa_y + 2*f11/speed",
            "C 70 73 2*f12/speed",
            "C 71 54 -4*c_bfwa_z",
            "C 71 56 -4*c_bfwa_z*x46",
            "C 71 71 2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            "C 72 55 -4*c_bfwa_z*t_w^2",
            "C 72 72 2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            "C 72 73 -i_wy*speed/r0",
            "C 73 70 -2*f12/speed",
            "C 73 72 i_wy*speed/r0",
            "C 73 73 2*f22/speed + 2*f33*a^2/speed",
            "C 74 37 -c_cpl_y",
            "C 74 41 c_cpl_y*l_end",
            "C 74 74 c_cpl_y + 4*c_cb_y",
            "C 74 76 4*c_cb_y*z12",
            "C 74 78 c_cpl_y*l_end",
            "C 74 79 -2*c_cb_y",
            "C 74 82 -2*c_cb_y",
            "C 75 38 -c_cpl_z",
            "C 75 40 -c_cpl_z*l_end",
            "C 75 75 c_cpl_z + 4*c_cb_z",
            "C 75 77 -c_cpl_z*l_end",
            "C 75 80 -2*c_cb_z",
            "C 75 83 -2*c_cb_z",
            "C 76 74 4*c_cb_y*z12",
            "C 76 76 4*c_cb_z*t_c^2 + 4*c_cb_y*z12^2",
            "C 76 79 -2*c_cb_y*z12",
            "C 76 81 -2*c_cb_z*t_c^2",
            "C 76 82 -2*c_cb_y*z12",
            "C 76 84 -2*c_cb_z*t_c^2",
            "C 77 38 c_cpl_z*l_end",
            "C 77 40 c_cpl_z*l_end^2",
            "C 77 75 -c_cpl_z*l_end",
            "C 77 77 4*c_cb_z*x12^2 + c_cpl_z*l_end^2",
            "C 77 80 2*c_cb_z*x12",
            "C 77 83 -2*c_cb_z*x12",
            "C 78 37 -c_cpl_y*l_end",
            "C 78 41 c_cpl_y*l_end^2",
            "C 78 74 c_cpl_y*l_end",
            "C 78 78 4*c_cb_y*x12^2 + c_cpl_y*l_end^2",
            "C 78 79 -2*c_cb_y*x12",
            "C 78 82 2*c_cb_y*x12",
            "C 79 74 -2*c_cb_y",
            "C 79 76 -2*c_cb_y*z12",
            "C 79 78 -2*c_cb_y*x12",
            "C 79 79 2*c_cb_y + 2*c_bbf_y",
            "C 79 85 -2*c_bbf_y",
            "C 79 87 2*c_bbf_y*z24",
            "C 80 75 -2*c_cb_z",
            "C 80 77 2*c_cb_z*x12",
            "C 80 80 2*c_cb_z + 2*c_bbf_z",
            "C 80 86 -2*c_bbf_z",
            "C 81 76 -2*c_cb_z*t_c^2",
            "C 81 81 2*c_cb_z*t_c^2 + 2*c_bbf_z*t_b^2",
            "C 81 87 -2*c_bbf_z*t_b^2",
            "C 82 74 -2*c_cb_y",
            "C 82 76 -2*c_cb_y*z12",
            "C 82 78 2*c_cb_y*x12",
            "C 82 82 2*c_cb_y + 2*c_bbf_y",
            "C 82 90 -2*c_bbf_y",
            "C 82 92 2*c_bbf_y*z24",
            "C 83 75 -2*c_cb_z",
            "C 83 77 -2*c_cb_z*x12",
            "C 83 83 2*c_cb_z + 2*c_bbf_z",
            "C 83 91 -2*c_bbf_z",
            "C 84 76 -2*c_cb_z*t_c^2",
            "C 84 84 2*c_cb_z*t_c^2 + 2*c_bbf_z*t_b^2",
            "C 84 92 -2*c_bbf_z*t_b^2",
            "C 85 79 -2*c_bbf_y",
            "C 85 85 2*c_bbf_y + 4*c_bfwa_y",
            "C 85 87 -2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            "C 85 95 -2*c_bfwa_y",
            "C 85 99 -2*c_bfwa_y",
            "C 86 80 -2*c_bbf_z",
            "C 86 86 2*c_bbf_z + 8*c_bfwa_z",
            "C 86 96 -4*c_bfwa_z",
            "C 86 100 -4*c_bfwa_z",
            "C 87 79 2*c_bbf_y*z24",
            "C 87 81 -2*c_bbf_z*t_b^2",
            "C 87 85 -2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            "C 87 87 2*c_bbf_z*t_b^2 + 2*c_bbf_y*z24^2 + 4*c_bfwa_y*z46^2 + 8*c_bfwa_z*t_w^2",
            "C 87 95 -2*c_bfwa_y*z46",
            "C 87 97 -4*c_bfwa_z*t_w^2",
            "C 87 99 -2*c_bfwa_y*z46",
            "C 87 101 -4*c_bfwa_z*t_w^2",
            "C 88 88 8*c_bfwa_z*x46^2 + 8*c_bfwa_z*l_a^2",
            "C 88 96 4*c_bfwa_z*x46",
            "C 88 100 -4*c_bfwa_z*x46",
            "C 89 89 4*c_bfwa_y*x46^2",
            "C 89 95 -2*c_bfwa_y*x46",
            "C 89 99 2*c_bfwa_y*x46",
            "C 90 82 -2*c_bbf_y",
            "C 90 90 2*c_bbf_y + 4*c_bfwa_y",
            "C 90 92 -2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            "C 90 103 -2*c_bfwa_y",
            "C 90 107 -2*c_bfwa_y",
            "C 91 83 -2*c_bbf_z",
            "C 91 91 2*c_bbf_z + 8*c_bfwa_z",
            "C 91 104 -4*c_bfwa_z",
            "C 91 108 -4*c_bfwa_z",
            "C 92 82 2*c_bbf_y*z24",
            "C 92 84 -2*c_bbf_z*t_b^2",
            "C 92 90 -2*c_bbf_y*z24 + 4*c_bfwa_y*z46",
            "C 92 92 2*c_bbf_z*t_b^2 + 2*c_bbf_y*z24^2 + 4*c_bfwa_y*z46^2 + 8*c_bfwa_z*t_w^2",
            "C 92 103 -2*c_bfwa_y*z46",
            "C 92 105 -4*c_bfwa_z*t_w^2",
            "C 92 107 -2*c_bfwa_y*z46",
            "C 92 109 -4*c_bfwa_z*t_w^2",
            "C 93 93 8*c_bfwa_z*x46^2 + 8*c_bfwa_z*l_a^2",
            "C 93 104 4*c_bfwa_z*x46",
            "C 93 108 -4*c_bfwa_z*x46",
            "C 94 94 4*c_bfwa_y*x46^2",
            "C 94 103 -2*c_bfwa_y*x46",
            "C 94 107 2*c_bfwa_y*x46",
            "C 95 85 -2*c_bfwa_y",
            "C 95 87 -2*c_bfwa_y*z46",
            "C 95 89 -2*c_bfwa_y*x46",
            "C 95 95 2*c_bfwa_y + 2*f11/speed",
            "C 95 98 2*f12/speed",
            "C 96 86 -4*c_bfwa_z",
            "C 96 88 4*c_bfwa_z*x46",
            "C 96 96 2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            "C 97 87 -4*c_bfwa_z*t_w^2",
            "C 97 97 2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            "C 97 98 -i_wy*speed/r0",
            "C 98 95 -2*f12/speed",
            "C 98 97 i_wy*speed/r0",
            "C 98 98 2*f22/speed + 2*f33*a^2/speed",
            "C 99 85 -2*c_bfwa_y",
            "C 99 87 -2*c_bfwa_y*z46",
            "C 99 89 2*c_bfwa_y*x46",
            "C 99 99 2*c_bfwa_y + 2*f11/speed",
            "C 99 102 2*f12/speed",
            "C 100 86 -4*c_bfwa_z",
            "C 100 88 -4*c_bfwa_z*x46",
            "C 100 100 2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            "C 101 87 -4*c_bfwa_z*t_w^2",
            "C 101 101 2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            "C 101 102 -i_wy*speed/r0",
            "C 102 99 -2*f12/speed",
            "C 102 101 i_wy*speed/r0",
            "C 102 102 2*f22/speed + 2*f33*a^2/speed",
            "C 103 90 -2*c_bfwa_y",
            "C 103 92 -2*c_bfwa_y*z46",
            "C 103 94 -2*c_bfwa_y*x46",
            "C 103 103 2*c_bfwa_y + 2*f11/speed",
            "C 103 106 2*f12/speed",
            "C 104 91 -4*c_bfwa_z",
            "C 104 93 4*c_bfwa_z*x46",
            "C 104 104 2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            "C 105 92 -4*c_bfwa_z*t_w^2",
            "C 105 105 2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            "C 105 106 -i_wy*speed/r0",
            "C 106 103 -2*f12/speed",
            "C 106 105 i_wy*speed/r0",
            "C 106 106 2*f22/speed + 2*f33*a^2/speed",
            "C 107 90 -2*c_bfwa_y",
            "C 107 92 -2*c_bfwa_y*z46",
            "C 107 94 2*c_bfwa_y*x46",
            "C 107 107 2*c_bfwa_y + 2*f11/speed",
            "C 107 110 2*f12/speed",
            "C 108 91 -4*c_bfwa_z",
            "C 108 93 -4*c_bfwa_z*x46",
            "C 108 108 2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z",
            "C 109 92 -4*c_bfwa_z*t_w^2",
            "C 109 109 2*a^2/(1/c_pad + 1/c_ballast + 1/c_subgrade) + 4*c_bfwa_z*t_w^2",
            "C 109 110 -i_wy*speed/r0",
            "C 110 107 -2*f12/speed",
            "C 110 109 i_wy*speed/r0",
            "C 110 110 2*f22/speed + 2*f33*a^2/speed",
            "K 0 0 k_cpl_y + 4*k_cb_y",
            "K 0 2 4*k_cb_y*z12",
            "K 0 4 -k_cpl_y*l_end",
            "K 0 5 -2*k_cb_y",
            "K 0 8 -2*k_cb_y",
            "K 0 37 -k_cpl_y",
            "K 0 41 -k_cpl_y*l_end",
            "K 1 1 k_cpl_z + 4*k_cb_z",
            "K 1 3 k_cpl_z*l_end",
            "K 1 6 -2*k_cb_z",
            "K 1 9 -2*k_cb_z",
            "K 1 38 -k_cpl_z",
            "K 1 40 k_cpl_z*l_end",
            "K 2 0 4*k_cb_y*z12",
            "K 2 2 4*k_cb_z*t_c^2 + 4*k_cb_y*z12^2",
            "K 2 5 -2*k_cb_y*z12",
            "K 2 7 -2*k_cb_z*t_c^2",
            "K 2 8 -2*k_cb_y*z12",
            "K 2 10 -2*k_cb_z*t_c^2",
            "K 3 1 k_cpl_z*l_end",
            "K 3 3 4*k_cb_z*x12^2 + k_cpl_z*l_end^2",
            "K 3 6 2*k_cb_z*x12",
            "K 3 9 -2*k_cb_z*x12",
            "K 3 38 -k_cpl_z*l_end",
            "K 3 40 k_cpl_z*l_end^2",
            "K 4 0 -k_cpl_y*l_end",
            "K 4 4 4*k_cb_y*x12^2 + 4*k_bbf_y*t_b^2 + k_cpl_y*l_end^2",
            "K 4 5 -2*k_cb_y*x12",
            "K 4 8 2*k_cb_y*x12",
            "K 4 15 -2*k_bbf_y*t_b^2",
            "K 4 20 -2*k_bbf_y*t_b^2",
            "K 4 37 k_cpl_y*l_end",
            "K 4 41 k_cpl_y*l_end^2",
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
            "K 37 0 -k_cpl_y",
            "K 37 4 k_cpl_y*l_end",
            "K 37 37 2*k_cpl_y + 4*k_cb_y",
            "K 37 39 4*k_cb_y*z12",
            "K 37 42 -2*k_cb_y",
            "K 37 45 -2*k_cb_y",
            "K 37 74 -k_cpl_y",
            "K 37 78 -k_cpl_y*l_end",
            "K 38 1 -k_cpl_z",
            "K 38 3 -k_cpl_z*l_end",
            "K 38 38 2*k_cpl_z + 4*k_cb_z",
            "K 38 43 -2*k_cb_z",
            "K 38 46 -2*k_cb_z",
            "K 38 75 -k_cpl_z",
            "K 38 77 k_cpl_z*l_end",
            "K 39 37 4*k_cb_y*z12",
            "K 39 39 4*k_cb_z*t_c^2 + 4*k_cb_y*z12^2",
            "K 39 42 -2*k_cb_y*z12",
            "K 39 44 -2*k_cb_z*t_c^2",
            "K 39 45 -2*k_cb_y*z12",
            "K 39 47 -2*k_cb_z*t_c^2",
            "K 40 1 k_cpl_z*l_end",
            "K 40 3 k_cpl_z*l_end^2",
            "K 40 40 2*k_cpl_z*l_end^2 + 4*k_cb_z*x12^2",
            "K 40 43 2*k_cb_z*x12",
            "K 40 46 -2*k_cb_z*x12",
            "K 40 75 -k_cpl_z*l_end",
            "K 40 77 k_cpl_z*l_end^2",
            "K 41 0 -k_cpl_y*l_end",
            "K 41 4 k_cpl_y*l_end^2",
            "K 41 41 2*k_cpl_y*l_end^2 + 4*k_cb_y*x12^2 + 4*k_bbf_y*t_b^2",
            "K 41 42 -2*k_cb_y*x12",
            "K 41 45 2*k_cb_y*x12",
            "K 41 52 -2*k_bbf_y*t_b^2",
            "K 41 57 -2*k_bbf_y*t_b^2",
            "K 41 74 k_cpl_y*l_end",
            "K 41 78 k_cpl_y*l_end^2",
            "K 42 37 -2*k_cb_y",
            "K 42 39 -2*k_cb_y*z12",
            "K 42 41 -2*k_cb_y*x12",
            "K 42 42 2*k_cb_y + 2*k_bbf_y",
            "K 42 48 -2*k_bbf_y",
            "K 42 50 2*k_bbf_y*z24",
            "K 43 38 -2*k_cb_z",
            "K 43 40 2*k_cb_z*x12",
            "K 43 43 2*k_cb_z + 4*k_bbf_z",
            "K 43 49 -4*k_bbf_z",
            "K 44 39 -2*k_cb_z*t_c^2",
            "K 44 44 2*k_cb_z*t_c^2 + 4*k_bbf_z*t_b^2",
            "K 44 50 -4*k_bbf_z*t_b^2",
            "K 45 37 -2*k_cb_y",
            "K 45 39 -2*k_cb_y*z12",
            "K 45 41 2*k_cb_y*x12",
            "K 45 45 2*k_cb_y + 2*k_bbf_y",
            "K 45 53 -2*k_bbf_y",
            "K 45 55 2*k_bbf_y*z24",
            "K 46 38 -2*k_cb_z",
            "K 46 40 -2*k_cb_z*x12",
            "K 46 46 2*k_cb_z + 4*k_bbf_z",
            "K 46 54 -4*k_bbf_z",
            "K 47 39 -2*k_cb_z*t_c^2",
            "K 47 47 2*k_cb_z*t_c^2 + 4*k_bbf_z*t_b^2",
            "K 47 55 -4*k_bbf_z*t_b^2",
            "K 48 42 -2*k_bbf_y",
            "K 48 48 2*k_bbf_y + 4*k_bfwa_y",
            "K 48 50 -2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            "K 48 58 -2*k_bfwa_y",
            "K 48 62 -2*k_bfwa_y",
            "K 49 43 -4*k_bbf_z",
            "K 49 49 4*k_bbf_z + 8*k_bfwa_z",
            "K 49 59 -4*k_bfwa_z",
            "K 49 63 -4*k_bfwa_z",
            "K 50 42 2*k_bbf_y*z24",
            "K 50 44 -4*k_bbf_z*t_b^2",
            "K 50 48 -2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            "K 50 50 2*k_bbf_y*z24^2 + 4*k_bbf_z*t_b^2 + 4*k_bfwa_y*z46^2 + 8*k_bfwa_z*t_w^2",
            "K 50 58 -2*k_bfwa_y*z46",
            "K 50 60 -4*k_bfwa_z*t_w^2",
            "K 50 62 -2*k_bfwa_y*z46",
            "K 50 64 -4*k_bfwa_z*t_w^2",
            "K 51 51 8*k_bfwa_z*x46^2 + 8*k_bfwa_z*l_a^2",
            "K 51 59 4*k_bfwa_z*x46",
            "K 51 63 -4*k_bfwa_z*x46",
            "K 52 41 -2*k_bbf_y*t_b^2",
            "K 52 52 2*k_bbf_y*t_b^2 + 4*k_bfwa_y*t_w^2 + 4*k_bfwa_y*x46^2",
            "K 52 58 -2*k_bfwa_y*x46",
            "K 52 61 -2*k_bfwa_y*t_w^2",
            "K 52 62 2*k_bfwa_y*x46",
            "K 52 65 -2*k_bfwa_y*t_w^2",
            "K 53 45 -2*k_bbf_y",
            "K 53 53 2*k_bbf_y + 4*k_bfwa_y",
            "K 53 55 -2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            "K 53 66 -2*k_bfwa_y",
            "K 53 70 -2*k_bfwa_y",
            "K 54 46 -4*k_bbf_z",
            "K 54 54 4*k_bbf_z + 8*k_bfwa_z",
            "K 54 67 -4*k_bfwa_z",
            "K 54 71 -4*k_bfwa_z",
            "K 55 45 2*k_bbf_y*z24",
            "K 55 47 -4*k_bbf_z*t_b^2",
            "K 55 53 -2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            "K 55 55 2*k_bbf_y*z24^2 + 4*k_bbf_z*t_b^2 + 4*k_bfwa_y*z46^2 + 8*k_bfwa_z*t_w^2",
            "K 55 66 -2*k_bfwa_y*z46",
            "K 55 68 -4*k_bfwa_z*t_w^2",
            "K 55 70 -2*k_bfwa_y*z46",
            "K 55 72 -4*k_bfwa_z*t_w^2",
            "K 56 56 8*k_bfwa_z*x46^2 + 8*k_bfwa_z*l_a^2",
            "K 56 67 4*k_bfwa_z*x46",
            "K 56 71 -4*k_bfwa_z*x46",
            "K 57 41 -2*k_bbf_y*t_b^2",
            "K 57 57 2*k_bbf_y*t_b^2 + 4*k_bfwa_y*t_w^2 + 4*k_bfwa_y*x46^2",
            "K 57 66 -2*k_bfwa_y*x46",
            "K 57 69 -2*k_bfwa_y*t_w^2",
            "K 57 70 2*k_bfwa_y*x46",
            "K 57 73 -2*k_bfwa_y*t_w^2",
            "K 58 48 -2*k_bfwa_y",
            "K 58 50 -2*k_bfwa_y*z46",
            "K 58 52 -2*k_bfwa_y*x46",
            "K 58 58 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            "K 58 61 -2*f11",
            "K 59 49 -4*k_bfwa_z",
            "K 59 51 4*k_bfwa_z*x46",
            "K 59 59 2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            "K 60 50 -4*k_bfwa_z*t_w^2",
            "K 60 60 2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            "K 61 52 -2*k_bfwa_y*t_w^2",
            "K 61 58 2*a*conicity*f33/r0",
            "K 61 61 -m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            "K 62 48 -2*k_bfwa_y",
            "K 62 50 -2*k_bfwa_y*z46",
            "K 62 52 2*k_bfwa_y*x46",
            "K 62 62 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            "K 62 65 -2*f11",
            "K 63 49 -4*k_bfwa_z",
            "K 63 51 -4*k_bfwa_z*x46",
            "K 63 63 2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            "K 64 50 -4*k_bfwa_z*t_w^2",
            "K 64 64 2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            "K 65 52 -2*k_bfwa_y*t_w^2",
            "K 65 62 2*a*conicity*f33/r0",
            "K 65 65 -m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            "K 66 53 -2*k_bfwa_y",
            "K 66 55 -2*k_bfwa_y*z46",
            "K 66 57 -2*k_bfwa_y*x46",
            "K 66 66 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            "K 66 69 -2*f11",
            "K 67 54 -4*k_bfwa_z",
            "K 67 56 4*k_bfwa_z*x46",
            "K 67 67 2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            "K 68 55 -4*k_bfwa_z*t_w^2",
            "K 68 68 2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            "K 69 57 -2*k_bfwa_y*t_w^2",
            "K 69 66 2*a*conicity*f33/r0",
            "K 69 69 -m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            "K 70 53 -2*k_bfwa_y",
            "K 70 55 -2*k_bfwa_y*z46",
            "K 70 57 2*k_bfwa_y*x46",
            "K 70 70 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            "K 70 73 -2*f11",
            "K 71 54 -4*k_bfwa_z",
            "K 71 56 -4*k_bfwa_z*x46",
            "K 71 71 2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            "K 72 55 -4*k_bfwa_z*t_w^2",
            "K 72 72 2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            "K 73 57 -2*k_bfwa_y*t_w^2",
            "K 73 70 2*a*conicity*f33/r0",
            "K 73 73 -m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            "K 74 37 -k_cpl_y",
            "K 74 41 k_cpl_y*l_end",
            "K 74 74 k_cpl_y + 4*k_cb_y",
            "K 74 76 4*k_cb_y*z12",
            "K 74 78 k_cpl_y*l_end",
            "K 74 79 -2*k_cb_y",
            "K 74 82 -2*k_cb_y",
            "K 75 38 -k_cpl_z",
            "K 75 40 -k_cpl_z*l_end",
            "K 75 75 k_cpl_z + 4*k_cb_z",
            "K 75 77 -k_cpl_z*l_end",
            "K 75 80 -2*k_cb_z",
            "K 75 83 -2*k_cb_z",
            "K 76 74 4*k_cb_y*z12",
            "K 76 76 4*k_cb_z*t_c^2 + 4*k_cb_y*z12^2",
            "K 76 79 -2*k_cb_y*z12",
            "K 76 81 -2*k_cb_z*t_c^2",
            "K 76 82 -2*k_cb_y*z12",
            "K 76 84 -2*k_cb_z*t_c^2",
            "K 77 38 k_cpl_z*l_end",
            "K 77 40 k_cpl_z*l_end^2",
            "K 77 75 -k_cpl_z*l_end",
            "K 77 77 4*k_cb_z*x12^2 + k_cpl_z*l_end^2",
            "K 77 80 2*k_cb_z*x12",
            "K 77 83 -2*k_cb_z*x12",
            "K 78 37 -k_cpl_y*l_end",
            "K 78 41 k_cpl_y*l_end^2",
            "K 78 74 k_cpl_y*l_end",
            "K 78 78 4*k_cb_y*x12^2 + 4*k_bbf_y*t_b^2 + k_cpl_y*l_end^2",
            "K 78 79 -2*k_cb_y*x12",
            "K 78 82 2*k_cb_y*x12",
            "K 78 89 -2*k_bbf_y*t_b^2",
            "K 78 94 -2*k_bbf_y*t_b^2",
            "K 79 74 -2*k_cb_y",
            "K 79 76 -2*k_cb_y*z12",
            "K 79 78 -2*k_cb_y*x12",
            "K 79 79 2*k_cb_y + 2*k_bbf_y",
            "K 79 85 -2*k_bbf_y",
            "K 79 87 2*k_bbf_y*z24",
            "K 80 75 -2*k_cb_z",
            "K 80 77 2*k_cb_z*x12",
            "K 80 80 2*k_cb_z + 4*k_bbf_z",
            "K 80 86 -4*k_bbf_z",
            "K 81 76 -2*k_cb_z*t_c^2",
            "K 81 81 2*k_cb_z*t_c^2 + 4*k_bbf_z*t_b^2",
            "K 81 87 -4*k_bbf_z*t_b^2",
            "K 82 74 -2*k_cb_y",
            "K 82 76 -2*k_cb_y*z12",
            "K 82 78 2*k_cb_y*x12",
            "K 82 82 2*k_cb_y + 2*k_bbf_y",
            "K 82 90 -2*k_bbf_y",
            "K 82 92 2*k_bbf_y*z24",
            "K 83 75 -2*k_cb_z",
            "K 83 77 -2*k_cb_z*x12",
            "K 83 83 2*k_cb_z + 4*k_bbf_z",
            "K 83 91 -4*k_bbf_z",
            "K 84 76 -2*k_cb_z*t_c^2",
            "K 84 84 2*k_cb_z*t_c^2 + 4*k_bbf_z*t_b^2",
            "K 84 92 -4*k_bbf_z*t_b^2",
            "K 85 79 -2*k_bbf_y",
            "K 85 85 2*k_bbf_y + 4*k_bfwa_y",
            "K 85 87 -2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            "K 85 95 -2*k_bfwa_y",
            "K 85 99 -2*k_bfwa_y",
            "K 86 80 -4*k_bbf_z",
            "K 86 86 4*k_bbf_z + 8*k_bfwa_z",
            "K 86 96 -4*k_bfwa_z",
            "K 86 100 -4*k_bfwa_z",
            "K 87 79 2*k_bbf_y*z24",
            "K 87 81 -4*k_bbf_z*t_b^2",
            "K 87 85 -2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            "K 87 87 2*k_bbf_y*z24^2 + 4*k_bbf_z*t_b^2 + 4*k_bfwa_y*z46^2 + 8*k_bfwa_z*t_w^2",
            "K 87 95 -2*k_bfwa_y*z46",
            "K 87 97 -4*k_bfwa_z*t_w^2",
            "K 87 99 -2*k_bfwa_y*z46",
            "K 87 101 -4*k_bfwa_z*t_w^2",
            "K 88 88 8*k_bfwa_z*x46^2 + 8*k_bfwa_z*l_a^2",
            "K 88 96 4*k_bfwa_z*x46",
            "K 88 100 -4*k_bfwa_z*x46",
            "K 89 78 -2*k_bbf_y*t_b^2",
            "K 89 89 2*k_bbf_y*t_b^2 + 4*k_bfwa_y*t_w^2 + 4*k_bfwa_y*x46^2",
            "K 89 95 -2*k_bfwa_y*x46",
            "K 89 98 -2*k_bfwa_y*t_w^2",
            "K 89 99 2*k_bfwa_y*x46",
            "K 89 102 -2*k_bfwa_y*t_w^2",
            "K 90 82 -2*k_bbf_y",
            "K 90 90 2*k_bbf_y + 4*k_bfwa_y",
            "K 90 92 -2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            "K 90 103 -2*k_bfwa_y",
            "K 90 107 -2*k_bfwa_y",
            "K 91 83 -4*k_bbf_z",
            "K 91 91 4*k_bbf_z + 8*k_bfwa_z",
            "K 91 104 -4*k_bfwa_z",
            "K 91 108 -4*k_bfwa_z",
            "K 92 82 2*k_bbf_y*z24",
            "K 92 84 -4*k_bbf_z*t_b^2",
            "K 92 90 -2*k_bbf_y*z24 + 4*k_bfwa_y*z46",
            "K 92 92 2*k_bbf_y*z24^2 + 4*k_bbf_z*t_b^2 + 4*k_bfwa_y*z46^2 + 8*k_bfwa_z*t_w^2",
            "K 92 103 -2*k_bfwa_y*z46",
            "K 92 105 -4*k_bfwa_z*t_w^2",
            "K 92 107 -2*k_bfwa_y*z46",
            "K 92 109 -4*k_bfwa_z*t_w^2",
            "K 93 93 8*k_bfwa_z*x46^2 + 8*k_bfwa_z*l_a^2",
            "K 93 104 4*k_bfwa_z*x46",
            "K 93 108 -4*k_bfwa_z*x46",
            "K 94 78 -2*k_bbf_y*t_b^2",
            "K 94 94 2*k_bbf_y*t_b^2 + 4*k_bfwa_y*t_w^2 + 4*k_bfwa_y*x46^2",
            "K 94 103 -2*k_bfwa_y*x46",
            "K 94 106 -2*k_bfwa_y*t_w^2",
            "K 94 107 2*k_bfwa_y*x46",
            "K 94 110 -2*k_bfwa_y*t_w^2",
            "K 95 85 -2*k_bfwa_y",
            "K 95 87 -2*k_bfwa_y*z46",
            "K 95 89 -2*k_bfwa_y*x46",
            "K 95 95 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            "K 95 98 -2*f11",
            "K 96 86 -4*k_bfwa_z",
            "K 96 88 4*k_bfwa_z*x46",
            "K 96 96 2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            "K 97 87 -4*k_bfwa_z*t_w^2",
            "K 97 97 2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            "K 98 89 -2*k_bfwa_y*t_w^2",
            "K 98 95 2*a*conicity*f33/r0",
            "K 98 98 -m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            "K 99 85 -2*k_bfwa_y",
            "K 99 87 -2*k_bfwa_y*z46",
            "K 99 89 2*k_bfwa_y*x46",
            "K 99 99 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            "K 99 102 -2*f11",
            "K 100 86 -4*k_bfwa_z",
            "K 100 88 -4*k_bfwa_z*x46",
            "K 100 100 2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            "K 101 87 -4*k_bfwa_z*t_w^2",
            "K 101 101 2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            "K 102 89 -2*k_bfwa_y*t_w^2",
            "K 102 99 2*a*conicity*f33/r0",
            "K 102 102 -m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            "K 103 90 -2*k_bfwa_y",
            "K 103 92 -2*k_bfwa_y*z46",
            "K 103 94 -2*k_bfwa_y*x46",
            "K 103 103 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            "K 103 106 -2*f11",
            "K 104 91 -4*k_bfwa_z",
            "K 104 93 4*k_bfwa_z*x46",
            "K 104 104 2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            "K 105 92 -4*k_bfwa_z*t_w^2",
            "K 105 105 2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            "K 106 94 -2*k_bfwa_y*t_w^2",
            "K 106 103 2*a*conicity*f33/r0",
            "K 106 106 -m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
            "K 107 90 -2*k_bfwa_y",
            "K 107 92 -2*k_bfwa_y*z46",
            "K 107 94 2*k_bfwa_y*x46",
            "K 107 107 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + 2*k_bfwa_y + m_w*conicity*g/a",
            "K 107 110 -2*f11",
            "K 108 91 -4*k_bfwa_z",
            "K 108 93 -4*k_bfwa_z*x46",
            "K 108 108 2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z",
            "K 109 92 -4*k_bfwa_z*t_w^2",
            "K 109 109 2*a^2/(1/k_pad + 1/k_ballast + 1/k_subgrade) + 4*k_bfwa_z*t_w^2",
            "K 110 94 -2*k_bfwa_y*t_w^2",
            "K 110 107 2*a*conicity*f33/r0",
            "K 110 110 -m_w*a*conicity*g - m_b*a*conicity*g/2 - m_bf*a*conicity*g/2 - m_c*a*conicity*g/4 + 2*k_bfwa_y*t_w^2 + 2*f12",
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
            "Ku 58 20 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            "Ku 59 12 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 59 13 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 60 12 a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 60 13 -a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 61 20 2*a*conicity*f33/r0",
            "Ku 62 21 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            "Ku 63 14 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 63 15 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 64 14 a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 64 15 -a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 65 21 2*a*conicity*f33/r0",
            "Ku 66 22 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            "Ku 67 16 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 67 17 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 68 16 a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 68 17 -a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 69 22 2*a*conicity*f33/r0",
            "Ku 70 23 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            "Ku 71 18 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 71 19 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 72 18 a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 72 19 -a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 73 23 2*a*conicity*f33/r0",
            "Ku 95 32 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            "Ku 96 24 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 96 25 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 97 24 a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 97 25 -a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 98 32 2*a*conicity*f33/r0",
            "Ku 99 33 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            "Ku 100 26 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 100 27 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 101 26 a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 101 27 -a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 102 33 2*a*conicity*f33/r0",
            "Ku 103 34 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            "Ku 104 28 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 104 29 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 105 28 a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 105 29 -a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 106 34 2*a*conicity*f33/r0",
            "Ku 107 35 m_b*conicity*g/(2*a) + m_bf*conicity*g/(2*a) + m_c*conicity*g/(4*a) + m_w*conicity*g/a",
            "Ku 108 30 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 108 31 1/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 109 30 a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 109 31 -a/(1/k_pad + 1/k_ballast + 1/k_subgrade)",
            "Ku 110 35 2*a*conicity*f33/r0",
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
            "Cu 58 20 2*f11/speed",
            "Cu 59 12 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 59 13 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 60 12 a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 60 13 -a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 61 20 -2*f12/speed",
            "Cu 62 21 2*f11/speed",
            "Cu 63 14 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 63 15 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 64 14 a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 64 15 -a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 65 21 -2*f12/speed",
            "Cu 66 22 2*f11/speed",
            "Cu 67 16 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 67 17 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 68 16 a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 68 17 -a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 69 22 -2*f12/speed",
            "Cu 70 23 2*f11/speed",
            "Cu 71 18 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 71 19 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 72 18 a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 72 19 -a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 73 23 -2*f12/speed",
            "Cu 95 32 2*f11/speed",
            "Cu 96 24 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 96 25 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 97 24 a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 97 25 -a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 98 32 -2*f12/speed",
            "Cu 99 33 2*f11/speed",
            "Cu 100 26 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 100 27 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 101 26 a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 101 27 -a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 102 33 -2*f12/speed",
            "Cu 103 34 2*f11/speed",
            "Cu 104 28 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 104 29 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 105 28 a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 105 29 -a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 106 34 -2*f12/speed",
            "Cu 107 35 2*f11/speed",
            "Cu 108 30 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 108 31 1/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 109 30 a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 109 31 -a/(1/c_pad + 1/c_ballast + 1/c_subgrade)",
            "Cu 110 35 -2*f12/speed",
            "static_load 1 0 m_c*g",
            "static_load 6 0 m_b*g",
            "static_load 9 0 m_b*g",
            "static_load 12 0 m_bf*g",
            "static_load 17 0 m_bf*g",
            "static_load 22 0 m_w*g",
            "static_load 26 0 m_w*g",
            "static_load 30 0 m_w*g",
            "static_load 34 0 m_w*g",
            "static_load 38 0 m_c*g",
            "static_load 43 0 m_b*g",
            "static_load 46 0 m_b*g",
            "static_load 49 0 m_bf*g",
            "static_load 54 0 m_bf*g",
            "static_load 59 0 m_w*g",
            "static_load 63 0 m_w*g",
            "static_load 67 0 m_w*g",
            "static_load 71 0 m_w*g",
            "static_load 75 0 m_c*g",
            "static_load 80 0 m_b*g",
            "static_load 83 0 m_b*g",
            "static_load 86 0 m_bf*g",
            "static_load 91 0 m_bf*g",
            "static_load 96 0 m_w*g",
            "static_load 100 0 m_w*g",
            "static_load 104 0 m_w*g",
            "static_load 108 0 m_w*g",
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
            "Co 6 38 1",
            "Co 7 37 1",
            "Co 8 38 1",
            "Co 8 40 -x12",
            "Co 9 37 1",
            "Co 9 41 x12",
            "Co 10 38 1",
            "Co 10 40 x12",
            "Co 11 37 1",
            "Co 11 41 -x12",
            "Co 12 75 1",
            "Co 13 74 1",
            "Co 14 75 1",
            "Co 14 77 -x12",
            "Co 15 74 1",
            "Co 15 78 x12",
            "Co 16 75 1",
            "Co 16 77 x12",
            "Co 17 74 1",
            "Co 17 78 -x12",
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
                "assumed: the train study of issue 10",
                (44, "k_cpl_z"),
                (10000000.0, "N/m"),
                Interval::NON_NEGATIVE,
                ("10 MN/m", "coupler vertical stiffness"),
            ),
            (
                "assumed: the train study of issue 10",
                (45, "k_cpl_y"),
                (10000000.0, "N/m"),
                Interval::NON_NEGATIVE,
                ("10 MN/m", "coupler lateral stiffness"),
            ),
            (
                "assumed: the train study of issue 10",
                (46, "c_cpl_z"),
                (50000.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                ("50 kN*s/m", "coupler vertical damping"),
            ),
            (
                "assumed: the train study of issue 10",
                (47, "c_cpl_y"),
                (50000.0, "N*s/m"),
                Interval::NON_NEGATIVE,
                ("50 kN*s/m", "coupler lateral damping"),
            ),
            (
                "assumed: ICF coach, 22.3 m over buffers",
                (48, "l_end"),
                (11.15, "m"),
                Interval::POSITIVE,
                ("11.15 m", "half length of a coach over its couplers"),
            ),
            (
                "assumed: standard ballasted-track values (Zhai)",
                (49, "k_pad"),
                (60000000.0, "N/m"),
                Interval::POSITIVE,
                ("60 MN/m", "rail pad stiffness under one wheel"),
            ),
            (
                "assumed: standard ballasted-track values (Zhai)",
                (50, "k_ballast"),
                (240000000.0, "N/m"),
                Interval::POSITIVE,
                ("240 MN/m", "ballast stiffness under one wheel"),
            ),
            (
                "assumed: standard ballasted-track values (Zhai)",
                (51, "k_subgrade"),
                (65000000.0, "N/m"),
                Interval::POSITIVE,
                ("65 MN/m", "subgrade stiffness under one wheel"),
            ),
            (
                "assumed: standard ballasted-track values (Zhai)",
                (52, "c_pad"),
                (50000.0, "N*s/m"),
                Interval::POSITIVE,
                ("50 kN*s/m", "rail pad damping under one wheel"),
            ),
            (
                "assumed: standard ballasted-track values (Zhai)",
                (53, "c_ballast"),
                (58800.0, "N*s/m"),
                Interval::POSITIVE,
                ("58.8 kN*s/m", "ballast damping under one wheel"),
            ),
            (
                "assumed: standard ballasted-track values (Zhai)",
                (54, "c_subgrade"),
                (31000.0, "N*s/m"),
                Interval::POSITIVE,
                ("31 kN*s/m", "subgrade damping under one wheel"),
            ),
        ],
    },
    derivative_constants: &[
        "M 0 0 1; M 1 1 1; M 37 37 1; M 38 38 1; M 74 74 1; M 75 75 1",
        "M 5 5 1; M 6 6 1; M 8 8 1; M 9 9 1; M 42 42 1; M 43 43 1; M 45 45 1; M 46 46 1; M 79 79 1; M 80 80 1; M 82 82 1; M 83 83 1",
        "M 11 11 1; M 12 12 1; M 16 16 1; M 17 17 1; M 48 48 1; M 49 49 1; M 53 53 1; M 54 54 1; M 85 85 1; M 86 86 1; M 90 90 1; M 91 91 1",
        "M 21 21 1; M 22 22 1; M 25 25 1; M 26 26 1; M 29 29 1; M 30 30 1; M 33 33 1; M 34 34 1; M 58 58 1; M 59 59 1; M 62 62 1; M 63 63 1; M 66 66 1; M 67 67 1; M 70 70 1; M 71 71 1; M 95 95 1; M 96 96 1; M 99 99 1; M 100 100 1; M 103 103 1; M 104 104 1; M 107 107 1; M 108 108 1",
        "M 2 2 1; M 39 39 1; M 76 76 1",
        "M 3 3 1; M 40 40 1; M 77 77 1",
        "M 4 4 1; M 41 41 1; M 78 78 1",
        "M 7 7 1; M 10 10 1; M 44 44 1; M 47 47 1; M 81 81 1; M 84 84 1",
        "M 13 13 1; M 18 18 1; M 50 50 1; M 55 55 1; M 87 87 1; M 92 92 1",
        "M 14 14 1; M 19 19 1; M 51 51 1; M 56 56 1; M 88 88 1; M 93 93 1",
        "M 15 15 1; M 20 20 1; M 52 52 1; M 57 57 1; M 89 89 1; M 94 94 1",
        "M 23 23 1; M 27 27 1; M 31 31 1; M 35 35 1; M 60 60 1; M 64 64 1; M 68 68 1; M 72 72 1; M 97 97 1; M 101 101 1; M 105 105 1; M 109 109 1",
        "",
        "M 24 24 1; M 28 28 1; M 32 32 1; M 36 36 1; M 61 61 1; M 65 65 1; M 69 69 1; M 73 73 1; M 98 98 1; M 102 102 1; M 106 106 1; M 110 110 1",
        "K 1 1 4; K 1 6 -2; K 1 9 -2; K 6 1 -2; K 6 6 2; K 9 1 -2; K 9 9 2; K 38 38 4; K 38 43 -2; K 38 46 -2; K 43 38 -2; K 43 43 2; K 46 38 -2; K 46 46 2; K 75 75 4; K 75 80 -2; K 75 83 -2; K 80 75 -2; K 80 80 2; K 83 75 -2; K 83 83 2",
        "K 0 0 4; K 0 5 -2; K 0 8 -2; K 5 0 -2; K 5 5 2; K 8 0 -2; K 8 8 2; K 37 37 4; K 37 42 -2; K 37 45 -2; K 42 37 -2; K 42 42 2; K 45 37 -2; K 45 45 2; K 74 74 4; K 74 79 -2; K 74 82 -2; K 79 74 -2; K 79 79 2; K 82 74 -2; K 82 82 2",
        "C 1 1 4; C 1 6 -2; C 1 9 -2; C 6 1 -2; C 6 6 2; C 9 1 -2; C 9 9 2; C 38 38 4; C 38 43 -2; C 38 46 -2; C 43 38 -2; C 43 43 2; C 46 38 -2; C 46 46 2; C 75 75 4; C 75 80 -2; C 75 83 -2; C 80 75 -2; C 80 80 2; C 83 75 -2; C 83 83 2",
        "C 0 0 4; C 0 5 -2; C 0 8 -2; C 5 0 -2; C 5 5 2; C 8 0 -2; C 8 8 2; C 37 37 4; C 37 42 -2; C 37 45 -2; C 42 37 -2; C 42 42 2; C 45 37 -2; C 45 45 2; C 74 74 4; C 74 79 -2; C 74 82 -2; C 79 74 -2; C 79 79 2; C 82 74 -2; C 82 82 2",
        "K 6 6 4; K 6 12 -4; K 9 9 4; K 9 17 -4; K 12 6 -4; K 12 12 4; K 17 9 -4; K 17 17 4; K 43 43 4; K 43 49 -4; K 46 46 4; K 46 54 -4; K 49 43 -4; K 49 49 4; K 54 46 -4; K 54 54 4; K 80 80 4; K 80 86 -4; K 83 83 4; K 83 91 -4; K 86 80 -4; K 86 86 4; K 91 83 -4; K 91 91 4",
        "K 5 5 2; K 5 11 -2; K 8 8 2; K 8 16 -2; K 11 5 -2; K 11 11 2; K 16 8 -2; K 16 16 2; K 42 42 2; K 42 48 -2; K 45 45 2; K 45 53 -2; K 48 42 -2; K 48 48 2; K 53 45 -2; K 53 53 2; K 79 79 2; K 79 85 -2; K 82 82 2; K 82 90 -2; K 85 79 -2; K 85 85 2; K 90 82 -2; K 90 90 2",
        "C 6 6 2; C 6 12 -2; C 9 9 2; C 9 17 -2; C 12 6 -2; C 12 12 2; C 17 9 -2; C 17 17 2; C 43 43 2; C 43 49 -2; C 46 46 2; C 46 54 -2; C 49 43 -2; C 49 49 2; C 54 46 -2; C 54 54 2; C 80 80 2; C 80 86 -2; C 83 83 2; C 83 91 -2; C 86 80 -2; C 86 86 2; C 91 83 -2; C 91 91 2",
        "C 5 5 2; C 5 11 -2; C 8 8 2; C 8 16 -2; C 11 5 -2; C 11 11 2; C 16 8 -2; C 16 16 2; C 42 42 2; C 42 48 -2; C 45 45 2; C 45 53 -2; C 48 42 -2; C 48 48 2; C 53 45 -2; C 53 53 2; C 79 79 2; C 79 85 -2; C 82 82 2; C 82 90 -2; C 85 79 -2; C 85 85 2; C 90 82 -2; C 90 90 2",
        "K 12 12 8; K 12 22 -4; K 12 26 -4; K 17 17 8; K 17 30 -4; K 17 34 -4; K 22 12 -4; K 22 22 4; K 26 12 -4; K 26 26 4; K 30 17 -4; K 30 30 4; K 34 17 -4; K 34 34 4; K 49 49 8; K 49 59 -4; K 49 63 -4; K 54 54 8; K 54 67 -4; K 54 71 -4; K 59 49 -4; K 59 59 4; K 63 49 -4; K 63 63 4; K 67 54 -4; K 67 67 4; K 71 54 -4; K 71 71 4; K 86 86 8; K 86 96 -4; K 86 100 -4; K 91 91 8; K 91 104 -4; K 91 108 -4; K 96 86 -4; K 96 96 4; K 100 86 -4; K 100 100 4; K 104 91 -4; K 104 104 4; K 108 91 -4; K 108 108 4",
        "K 11 11 4; K 11 21 -2; K 11 25 -2; K 16 16 4; K 16 29 -2; K 16 33 -2; K 21 11 -2; K 21 21 2; K 25 11 -2; K 25 25 2; K 29 16 -2; K 29 29 2; K 33 16 -2; K 33 33 2; K 48 48 4; K 48 58 -2; K 48 62 -2; K 53 53 4; K 53 66 -2; K 53 70 -2; K 58 48 -2; K 58 58 2; K 62 48 -2; K 62 62 2; K 66 53 -2; K 66 66 2; K 70 53 -2; K 70 70 2; K 85 85 4; K 85 95 -2; K 85 99 -2; K 90 90 4; K 90 103 -2; K 90 107 -2; K 95 85 -2; K 95 95 2; K 99 85 -2; K 99 99 2; K 103 90 -2; K 103 103 2; K 107 90 -2; K 107 107 2",
        "C 12 12 8; C 12 22 -4; C 12 26 -4; C 17 17 8; C 17 30 -4; C 17 34 -4; C 22 12 -4; C 22 22 4; C 26 12 -4; C 26 26 4; C 30 17 -4; C 30 30 4; C 34 17 -4; C 34 34 4; C 49 49 8; C 49 59 -4; C 49 63 -4; C 54 54 8; C 54 67 -4; C 54 71 -4; C 59 49 -4; C 59 59 4; C 63 49 -4; C 63 63 4; C 67 54 -4; C 67 67 4; C 71 54 -4; C 71 71 4; C 86 86 8; C 86 96 -4; C 86 100 -4; C 91 91 8; C 91 104 -4; C 91 108 -4; C 96 86 -4; C 96 96 4; C 100 86 -4; C 100 100 4; C 104 91 -4; C 104 104 4; C 108 91 -4; C 108 108 4",
        "C 11 11 4; C 11 21 -2; C 11 25 -2; C 16 16 4; C 16 29 -2; C 16 33 -2; C 21 11 -2; C 21 21 2; C 25 11 -2; C 25 25 2; C 29 16 -2; C 29 29 2; C 33 16 -2; C 33 33 2; C 48 48 4; C 48 58 -2; C 48 62 -2; C 53 53 4; C 53 66 -2; C 53 70 -2; C 58 48 -2; C 58 58 2; C 62 48 -2; C 62 62 2; C 66 53 -2; C 66 66 2; C 70 53 -2; C 70 70 2; C 85 85 4; C 85 95 -2; C 85 99 -2; C 90 90 4; C 90 103 -2; C 90 107 -2; C 95 85 -2; C 95 95 2; C 99 85 -2; C 99 99 2; C 103 90 -2; C 103 103 2; C 107 90 -2; C 107 107 2",
        "",
        "",
        "",
        "",
        "",
        "",
        "Co 2 3 -1; Co 3 4 1; Co 4 3 1; Co 5 4 -1; Co 8 40 -1; Co 9 41 1; Co 10 40 1; Co 11 41 -1; Co 14 77 -1; Co 15 78 1; Co 16 77 1; Co 17 78 -1; x 0 0 1; x 1 0 1; x 2 0 1; x 3 0 1; x 4 0 -1; x 5 0 -1; x 6 0 -1; x 7 0 -1; x 8 0 1; x 9 0 1; x 10 0 -1; x 11 0 -1; x 12 0 1; x 13 0 1; x 14 0 1; x 15 0 1; x 16 0 -1; x 17 0 -1; x 18 0 -1; x 19 0 -1; x 20 0 1; x 21 0 1; x 22 0 -1; x 23 0 -1; x 24 0 1; x 25 0 1; x 26 0 1; x 27 0 1; x 28 0 -1; x 29 0 -1; x 30 0 -1; x 31 0 -1; x 32 0 1; x 33 0 1; x 34 0 -1; x 35 0 -1",
        "x 0 0 1; x 1 0 1; x 2 0 -1; x 3 0 -1; x 4 0 1; x 5 0 1; x 6 0 -1; x 7 0 -1; x 8 0 1; x 9 0 -1; x 10 0 1; x 11 0 -1; x 12 0 1; x 13 0 1; x 14 0 -1; x 15 0 -1; x 16 0 1; x 17 0 1; x 18 0 -1; x 19 0 -1; x 20 0 1; x 21 0 -1; x 22 0 1; x 23 0 -1; x 24 0 1; x 25 0 1; x 26 0 -1; x 27 0 -1; x 28 0 1; x 29 0 1; x 30 0 -1; x 31 0 -1; x 32 0 1; x 33 0 -1; x 34 0 1; x 35 0 -1",
        "",
        "",
        "",
        "K 21 24 -2; K 25 28 -2; K 29 32 -2; K 33 36 -2; K 58 61 -2; K 62 65 -2; K 66 69 -2; K 70 73 -2; K 95 98 -2; K 99 102 -2; K 103 106 -2; K 107 110 -2",
        "K 24 24 2; K 28 28 2; K 32 32 2; K 36 36 2; K 61 61 2; K 65 65 2; K 69 69 2; K 73 73 2; K 98 98 2; K 102 102 2; K 106 106 2; K 110 110 2",
        "",
        "",
        "",
        "",
        "",
        "K 1 1 1; K 1 38 -1; K 38 1 -1; K 38 38 2; K 38 75 -1; K 75 38 -1; K 75 75 1",
        "K 0 0 1; K 0 37 -1; K 37 0 -1; K 37 37 2; K 37 74 -1; K 74 37 -1; K 74 74 1",
        "C 1 1 1; C 1 38 -1; C 38 1 -1; C 38 38 2; C 38 75 -1; C 75 38 -1; C 75 75 1",
        "C 0 0 1; C 0 37 -1; C 37 0 -1; C 37 37 2; C 37 74 -1; C 74 37 -1; C 74 74 1",
        "x 12 0 -2; x 13 0 -2; x 14 0 -2; x 15 0 -2; x 16 0 -2; x 17 0 -2; x 18 0 -2; x 19 0 -2; x 20 0 -2; x 21 0 -2; x 22 0 -2; x 23 0 -2; x 24 0 -4; x 25 0 -4; x 26 0 -4; x 27 0 -4; x 28 0 -4; x 29 0 -4; x 30 0 -4; x 31 0 -4; x 32 0 -4; x 33 0 -4; x 34 0 -4; x 35 0 -4",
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
    /// coupler vertical stiffness, N/m (model file: 10 MN/m; assumed: the train study of issue 10)
    pub k_cpl_z: f64,
    /// coupler lateral stiffness, N/m (model file: 10 MN/m; assumed: the train study of issue 10)
    pub k_cpl_y: f64,
    /// coupler vertical damping, N*s/m (model file: 50 kN*s/m; assumed: the train study of issue 10)
    pub c_cpl_z: f64,
    /// coupler lateral damping, N*s/m (model file: 50 kN*s/m; assumed: the train study of issue 10)
    pub c_cpl_y: f64,
    /// half length of a coach over its couplers, m (model file: 11.15 m; assumed: ICF coach, 22.3 m over buffers)
    pub l_end: f64,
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
        k_cpl_z: 10000000.0,
        k_cpl_y: 10000000.0,
        c_cpl_z: 50000.0,
        c_cpl_y: 50000.0,
        l_end: 11.15,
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
            .f12, self.f22, self.f33, self.speed, self.r0, self.g, self.k_cpl_z, self
            .k_cpl_y, self.c_cpl_z, self.c_cpl_y, self.l_end, self.k_pad, self.k_ballast,
            self.k_subgrade, self.c_pad, self.c_ballast, self.c_subgrade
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
                (MatrixKind::K, 58, 58, t0),
                (MatrixKind::K, 61, 61, t1),
                (MatrixKind::K, 62, 62, t0),
                (MatrixKind::K, 65, 65, t1),
                (MatrixKind::K, 66, 66, t0),
                (MatrixKind::K, 69, 69, t1),
                (MatrixKind::K, 70, 70, t0),
                (MatrixKind::K, 73, 73, t1),
                (MatrixKind::K, 95, 95, t0),
                (MatrixKind::K, 98, 98, t1),
                (MatrixKind::K, 99, 99, t0),
                (MatrixKind::K, 102, 102, t1),
                (MatrixKind::K, 103, 103, t0),
                (MatrixKind::K, 106, 106, t1),
                (MatrixKind::K, 107, 107, t0),
                (MatrixKind::K, 110, 110, t1),
                (MatrixKind::Ku, 21, 8, t0),
                (MatrixKind::Ku, 25, 9, t0),
                (MatrixKind::Ku, 29, 10, t0),
                (MatrixKind::Ku, 33, 11, t0),
                (MatrixKind::Ku, 58, 20, t0),
                (MatrixKind::Ku, 62, 21, t0),
                (MatrixKind::Ku, 66, 22, t0),
                (MatrixKind::Ku, 70, 23, t0),
                (MatrixKind::Ku, 95, 32, t0),
                (MatrixKind::Ku, 99, 33, t0),
                (MatrixKind::Ku, 103, 34, t0),
                (MatrixKind::Ku, 107, 35, t0),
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
                (MatrixKind::K, 58, 58, t0),
                (MatrixKind::K, 61, 61, t1),
                (MatrixKind::K, 62, 62, t0),
                (MatrixKind::K, 65, 65, t1),
                (MatrixKind::K, 66, 66, t0),
                (MatrixKind::K, 69, 69, t1),
                (MatrixKind::K, 70, 70, t0),
                (MatrixKind::K, 73, 73, t1),
                (MatrixKind::K, 95, 95, t0),
                (MatrixKind::K, 98, 98, t1),
                (MatrixKind::K, 99, 99, t0),
                (MatrixKind::K, 102, 102, t1),
                (MatrixKind::K, 103, 103, t0),
                (MatrixKind::K, 106, 106, t1),
                (MatrixKind::K, 107, 107, t0),
                (MatrixKind::K, 110, 110, t1),
                (MatrixKind::Ku, 21, 8, t0),
                (MatrixKind::Ku, 25, 9, t0),
                (MatrixKind::Ku, 29, 10, t0),
                (MatrixKind::Ku, 33, 11, t0),
                (MatrixKind::Ku, 58, 20, t0),
                (MatrixKind::Ku, 62, 21, t0),
                (MatrixKind::Ku, 66, 22, t0),
                (MatrixKind::Ku, 70, 23, t0),
                (MatrixKind::Ku, 95, 32, t0),
                (MatrixKind::Ku, 99, 33, t0),
                (MatrixKind::Ku, 103, 34, t0),
                (MatrixKind::Ku, 107, 35, t0),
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
                (MatrixKind::K, 58, 58, t0),
                (MatrixKind::K, 61, 61, t1),
                (MatrixKind::K, 62, 62, t0),
                (MatrixKind::K, 65, 65, t1),
                (MatrixKind::K, 66, 66, t0),
                (MatrixKind::K, 69, 69, t1),
                (MatrixKind::K, 70, 70, t0),
                (MatrixKind::K, 73, 73, t1),
                (MatrixKind::K, 95, 95, t0),
                (MatrixKind::K, 98, 98, t1),
                (MatrixKind::K, 99, 99, t0),
                (MatrixKind::K, 102, 102, t1),
                (MatrixKind::K, 103, 103, t0),
                (MatrixKind::K, 106, 106, t1),
                (MatrixKind::K, 107, 107, t0),
                (MatrixKind::K, 110, 110, t1),
                (MatrixKind::Ku, 21, 8, t0),
                (MatrixKind::Ku, 25, 9, t0),
                (MatrixKind::Ku, 29, 10, t0),
                (MatrixKind::Ku, 33, 11, t0),
                (MatrixKind::Ku, 58, 20, t0),
                (MatrixKind::Ku, 62, 21, t0),
                (MatrixKind::Ku, 66, 22, t0),
                (MatrixKind::Ku, 70, 23, t0),
                (MatrixKind::Ku, 95, 32, t0),
                (MatrixKind::Ku, 99, 33, t0),
                (MatrixKind::Ku, 103, 34, t0),
                (MatrixKind::Ku, 107, 35, t0),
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
                (MatrixKind::K, 58, 58, t0),
                (MatrixKind::K, 61, 61, t1),
                (MatrixKind::K, 62, 62, t0),
                (MatrixKind::K, 65, 65, t1),
                (MatrixKind::K, 66, 66, t0),
                (MatrixKind::K, 69, 69, t1),
                (MatrixKind::K, 70, 70, t0),
                (MatrixKind::K, 73, 73, t1),
                (MatrixKind::K, 95, 95, t0),
                (MatrixKind::K, 98, 98, t1),
                (MatrixKind::K, 99, 99, t0),
                (MatrixKind::K, 102, 102, t1),
                (MatrixKind::K, 103, 103, t0),
                (MatrixKind::K, 106, 106, t1),
                (MatrixKind::K, 107, 107, t0),
                (MatrixKind::K, 110, 110, t1),
                (MatrixKind::Ku, 21, 8, t0),
                (MatrixKind::Ku, 25, 9, t0),
                (MatrixKind::Ku, 29, 10, t0),
                (MatrixKind::Ku, 33, 11, t0),
                (MatrixKind::Ku, 58, 20, t0),
                (MatrixKind::Ku, 62, 21, t0),
                (MatrixKind::Ku, 66, 22, t0),
                (MatrixKind::Ku, 70, 23, t0),
                (MatrixKind::Ku, 95, 32, t0),
                (MatrixKind::Ku, 99, 33, t0),
                (MatrixKind::Ku, 103, 34, t0),
                (MatrixKind::Ku, 107, 35, t0),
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
                (MatrixKind::C, 60, 61, t1),
                (MatrixKind::C, 61, 60, t0),
                (MatrixKind::C, 64, 65, t1),
                (MatrixKind::C, 65, 64, t0),
                (MatrixKind::C, 68, 69, t1),
                (MatrixKind::C, 69, 68, t0),
                (MatrixKind::C, 72, 73, t1),
                (MatrixKind::C, 73, 72, t0),
                (MatrixKind::C, 97, 98, t1),
                (MatrixKind::C, 98, 97, t0),
                (MatrixKind::C, 101, 102, t1),
                (MatrixKind::C, 102, 101, t0),
                (MatrixKind::C, 105, 106, t1),
                (MatrixKind::C, 106, 105, t0),
                (MatrixKind::C, 109, 110, t1),
                (MatrixKind::C, 110, 109, t0),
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
        let t1 = 4.0 * t0;
        let t2 = 2.0 * t0;
        let t3 = -t2;
        let t4 = f64::powi(p[32], 2);
        let t5 = 4.0 * t4;
        let t6 = 2.0 * p[32];
        let t7 = -t6;
        d.set(
            &[
                (MatrixKind::K, 2, 2, t1),
                (MatrixKind::K, 2, 7, t3),
                (MatrixKind::K, 2, 10, t3),
                (MatrixKind::K, 3, 3, t5),
                (MatrixKind::K, 3, 6, t6),
                (MatrixKind::K, 3, 9, t7),
                (MatrixKind::K, 6, 3, t6),
                (MatrixKind::K, 7, 2, t3),
                (MatrixKind::K, 7, 7, t2),
                (MatrixKind::K, 9, 3, t7),
                (MatrixKind::K, 10, 2, t3),
                (MatrixKind::K, 10, 10, t2),
                (MatrixKind::K, 39, 39, t1),
                (MatrixKind::K, 39, 44, t3),
                (MatrixKind::K, 39, 47, t3),
                (MatrixKind::K, 40, 40, t5),
                (MatrixKind::K, 40, 43, t6),
                (MatrixKind::K, 40, 46, t7),
                (MatrixKind::K, 43, 40, t6),
                (MatrixKind::K, 44, 39, t3),
                (MatrixKind::K, 44, 44, t2),
                (MatrixKind::K, 46, 40, t7),
                (MatrixKind::K, 47, 39, t3),
                (MatrixKind::K, 47, 47, t2),
                (MatrixKind::K, 76, 76, t1),
                (MatrixKind::K, 76, 81, t3),
                (MatrixKind::K, 76, 84, t3),
                (MatrixKind::K, 77, 77, t5),
                (MatrixKind::K, 77, 80, t6),
                (MatrixKind::K, 77, 83, t7),
                (MatrixKind::K, 80, 77, t6),
                (MatrixKind::K, 81, 76, t3),
                (MatrixKind::K, 81, 81, t2),
                (MatrixKind::K, 83, 77, t7),
                (MatrixKind::K, 84, 76, t3),
                (MatrixKind::K, 84, 84, t2),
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
        let t1 = f64::powi(p[29], 2);
        let t2 = 4.0 * t1;
        let t3 = -(2.0 * p[29]);
        let t4 = f64::powi(p[32], 2);
        let t5 = 4.0 * t4;
        let t6 = 2.0 * p[32];
        let t7 = -t6;
        d.set(
            &[
                (MatrixKind::K, 0, 2, t0),
                (MatrixKind::K, 2, 0, t0),
                (MatrixKind::K, 2, 2, t2),
                (MatrixKind::K, 2, 5, t3),
                (MatrixKind::K, 2, 8, t3),
                (MatrixKind::K, 4, 4, t5),
                (MatrixKind::K, 4, 5, t7),
                (MatrixKind::K, 4, 8, t6),
                (MatrixKind::K, 5, 2, t3),
                (MatrixKind::K, 5, 4, t7),
                (MatrixKind::K, 8, 2, t3),
                (MatrixKind::K, 8, 4, t6),
                (MatrixKind::K, 37, 39, t0),
                (MatrixKind::K, 39, 37, t0),
                (MatrixKind::K, 39, 39, t2),
                (MatrixKind::K, 39, 42, t3),
                (MatrixKind::K, 39, 45, t3),
                (MatrixKind::K, 41, 41, t5),
                (MatrixKind::K, 41, 42, t7),
                (MatrixKind::K, 41, 45, t6),
                (MatrixKind::K, 42, 39, t3),
                (MatrixKind::K, 42, 41, t7),
                (MatrixKind::K, 45, 39, t3),
                (MatrixKind::K, 45, 41, t6),
                (MatrixKind::K, 74, 76, t0),
                (MatrixKind::K, 76, 74, t0),
                (MatrixKind::K, 76, 76, t2),
                (MatrixKind::K, 76, 79, t3),
                (MatrixKind::K, 76, 82, t3),
                (MatrixKind::K, 78, 78, t5),
                (MatrixKind::K, 78, 79, t7),
                (MatrixKind::K, 78, 82, t6),
                (MatrixKind::K, 79, 76, t3),
                (MatrixKind::K, 79, 78, t7),
                (MatrixKind::K, 82, 76, t3),
                (MatrixKind::K, 82, 78, t6),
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
        let t1 = 4.0 * t0;
        let t2 = 2.0 * t0;
        let t3 = -t2;
        let t4 = f64::powi(p[32], 2);
        let t5 = 4.0 * t4;
        let t6 = 2.0 * p[32];
        let t7 = -t6;
        d.set(
            &[
                (MatrixKind::C, 2, 2, t1),
                (MatrixKind::C, 2, 7, t3),
                (MatrixKind::C, 2, 10, t3),
                (MatrixKind::C, 3, 3, t5),
                (MatrixKind::C, 3, 6, t6),
                (MatrixKind::C, 3, 9, t7),
                (MatrixKind::C, 6, 3, t6),
                (MatrixKind::C, 7, 2, t3),
                (MatrixKind::C, 7, 7, t2),
                (MatrixKind::C, 9, 3, t7),
                (MatrixKind::C, 10, 2, t3),
                (MatrixKind::C, 10, 10, t2),
                (MatrixKind::C, 39, 39, t1),
                (MatrixKind::C, 39, 44, t3),
                (MatrixKind::C, 39, 47, t3),
                (MatrixKind::C, 40, 40, t5),
                (MatrixKind::C, 40, 43, t6),
                (MatrixKind::C, 40, 46, t7),
                (MatrixKind::C, 43, 40, t6),
                (MatrixKind::C, 44, 39, t3),
                (MatrixKind::C, 44, 44, t2),
                (MatrixKind::C, 46, 40, t7),
                (MatrixKind::C, 47, 39, t3),
                (MatrixKind::C, 47, 47, t2),
                (MatrixKind::C, 76, 76, t1),
                (MatrixKind::C, 76, 81, t3),
                (MatrixKind::C, 76, 84, t3),
                (MatrixKind::C, 77, 77, t5),
                (MatrixKind::C, 77, 80, t6),
                (MatrixKind::C, 77, 83, t7),
                (MatrixKind::C, 80, 77, t6),
                (MatrixKind::C, 81, 76, t3),
                (MatrixKind::C, 81, 81, t2),
                (MatrixKind::C, 83, 77, t7),
                (MatrixKind::C, 84, 76, t3),
                (MatrixKind::C, 84, 84, t2),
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
        let t1 = f64::powi(p[29], 2);
        let t2 = 4.0 * t1;
        let t3 = -(2.0 * p[29]);
        let t4 = f64::powi(p[32], 2);
        let t5 = 4.0 * t4;
        let t6 = 2.0 * p[32];
        let t7 = -t6;
        d.set(
            &[
                (MatrixKind::C, 0, 2, t0),
                (MatrixKind::C, 2, 0, t0),
                (MatrixKind::C, 2, 2, t2),
                (MatrixKind::C, 2, 5, t3),
                (MatrixKind::C, 2, 8, t3),
                (MatrixKind::C, 4, 4, t5),
                (MatrixKind::C, 4, 5, t7),
                (MatrixKind::C, 4, 8, t6),
                (MatrixKind::C, 5, 2, t3),
                (MatrixKind::C, 5, 4, t7),
                (MatrixKind::C, 8, 2, t3),
                (MatrixKind::C, 8, 4, t6),
                (MatrixKind::C, 37, 39, t0),
                (MatrixKind::C, 39, 37, t0),
                (MatrixKind::C, 39, 39, t2),
                (MatrixKind::C, 39, 42, t3),
                (MatrixKind::C, 39, 45, t3),
                (MatrixKind::C, 41, 41, t5),
                (MatrixKind::C, 41, 42, t7),
                (MatrixKind::C, 41, 45, t6),
                (MatrixKind::C, 42, 39, t3),
                (MatrixKind::C, 42, 41, t7),
                (MatrixKind::C, 45, 39, t3),
                (MatrixKind::C, 45, 41, t6),
                (MatrixKind::C, 74, 76, t0),
                (MatrixKind::C, 76, 74, t0),
                (MatrixKind::C, 76, 76, t2),
                (MatrixKind::C, 76, 79, t3),
                (MatrixKind::C, 76, 82, t3),
                (MatrixKind::C, 78, 78, t5),
                (MatrixKind::C, 78, 79, t7),
                (MatrixKind::C, 78, 82, t6),
                (MatrixKind::C, 79, 76, t3),
                (MatrixKind::C, 79, 78, t7),
                (MatrixKind::C, 82, 76, t3),
                (MatrixKind::C, 82, 78, t6),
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
                (MatrixKind::K, 44, 44, t1),
                (MatrixKind::K, 44, 50, t2),
                (MatrixKind::K, 47, 47, t1),
                (MatrixKind::K, 47, 55, t2),
                (MatrixKind::K, 50, 44, t2),
                (MatrixKind::K, 50, 50, t1),
                (MatrixKind::K, 55, 47, t2),
                (MatrixKind::K, 55, 55, t1),
                (MatrixKind::K, 81, 81, t1),
                (MatrixKind::K, 81, 87, t2),
                (MatrixKind::K, 84, 84, t1),
                (MatrixKind::K, 84, 92, t2),
                (MatrixKind::K, 87, 81, t2),
                (MatrixKind::K, 87, 87, t1),
                (MatrixKind::K, 92, 84, t2),
                (MatrixKind::K, 92, 92, t1),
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
        let t1 = 4.0 * t0;
        let t2 = 2.0 * t0;
        let t3 = -t2;
        let t4 = 2.0 * p[30];
        let t5 = -t4;
        let t6 = f64::powi(p[30], 2);
        let t7 = 2.0 * t6;
        d.set(
            &[
                (MatrixKind::K, 4, 4, t1),
                (MatrixKind::K, 4, 15, t3),
                (MatrixKind::K, 4, 20, t3),
                (MatrixKind::K, 5, 13, t4),
                (MatrixKind::K, 8, 18, t4),
                (MatrixKind::K, 11, 13, t5),
                (MatrixKind::K, 13, 5, t4),
                (MatrixKind::K, 13, 11, t5),
                (MatrixKind::K, 13, 13, t7),
                (MatrixKind::K, 15, 4, t3),
                (MatrixKind::K, 15, 15, t2),
                (MatrixKind::K, 16, 18, t5),
                (MatrixKind::K, 18, 8, t4),
                (MatrixKind::K, 18, 16, t5),
                (MatrixKind::K, 18, 18, t7),
                (MatrixKind::K, 20, 4, t3),
                (MatrixKind::K, 20, 20, t2),
                (MatrixKind::K, 41, 41, t1),
                (MatrixKind::K, 41, 52, t3),
                (MatrixKind::K, 41, 57, t3),
                (MatrixKind::K, 42, 50, t4),
                (MatrixKind::K, 45, 55, t4),
                (MatrixKind::K, 48, 50, t5),
                (MatrixKind::K, 50, 42, t4),
                (MatrixKind::K, 50, 48, t5),
                (MatrixKind::K, 50, 50, t7),
                (MatrixKind::K, 52, 41, t3),
                (MatrixKind::K, 52, 52, t2),
                (MatrixKind::K, 53, 55, t5),
                (MatrixKind::K, 55, 45, t4),
                (MatrixKind::K, 55, 53, t5),
                (MatrixKind::K, 55, 55, t7),
                (MatrixKind::K, 57, 41, t3),
                (MatrixKind::K, 57, 57, t2),
                (MatrixKind::K, 78, 78, t1),
                (MatrixKind::K, 78, 89, t3),
                (MatrixKind::K, 78, 94, t3),
                (MatrixKind::K, 79, 87, t4),
                (MatrixKind::K, 82, 92, t4),
                (MatrixKind::K, 85, 87, t5),
                (MatrixKind::K, 87, 79, t4),
                (MatrixKind::K, 87, 85, t5),
                (MatrixKind::K, 87, 87, t7),
                (MatrixKind::K, 89, 78, t3),
                (MatrixKind::K, 89, 89, t2),
                (MatrixKind::K, 90, 92, t5),
                (MatrixKind::K, 92, 82, t4),
                (MatrixKind::K, 92, 90, t5),
                (MatrixKind::K, 92, 92, t7),
                (MatrixKind::K, 94, 78, t3),
                (MatrixKind::K, 94, 94, t2),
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
                (MatrixKind::C, 44, 44, t1),
                (MatrixKind::C, 44, 50, t2),
                (MatrixKind::C, 47, 47, t1),
                (MatrixKind::C, 47, 55, t2),
                (MatrixKind::C, 50, 44, t2),
                (MatrixKind::C, 50, 50, t1),
                (MatrixKind::C, 55, 47, t2),
                (MatrixKind::C, 55, 55, t1),
                (MatrixKind::C, 81, 81, t1),
                (MatrixKind::C, 81, 87, t2),
                (MatrixKind::C, 84, 84, t1),
                (MatrixKind::C, 84, 92, t2),
                (MatrixKind::C, 87, 81, t2),
                (MatrixKind::C, 87, 87, t1),
                (MatrixKind::C, 92, 84, t2),
                (MatrixKind::C, 92, 92, t1),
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
                (MatrixKind::C, 42, 50, t0),
                (MatrixKind::C, 45, 55, t0),
                (MatrixKind::C, 48, 50, t1),
                (MatrixKind::C, 50, 42, t0),
                (MatrixKind::C, 50, 48, t1),
                (MatrixKind::C, 50, 50, t3),
                (MatrixKind::C, 53, 55, t1),
                (MatrixKind::C, 55, 45, t0),
                (MatrixKind::C, 55, 53, t1),
                (MatrixKind::C, 55, 55, t3),
                (MatrixKind::C, 79, 87, t0),
                (MatrixKind::C, 82, 92, t0),
                (MatrixKind::C, 85, 87, t1),
                (MatrixKind::C, 87, 79, t0),
                (MatrixKind::C, 87, 85, t1),
                (MatrixKind::C, 87, 87, t3),
                (MatrixKind::C, 90, 92, t1),
                (MatrixKind::C, 92, 82, t0),
                (MatrixKind::C, 92, 90, t1),
                (MatrixKind::C, 92, 92, t3),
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
                (MatrixKind::K, 50, 50, t1),
                (MatrixKind::K, 50, 60, t3),
                (MatrixKind::K, 50, 64, t3),
                (MatrixKind::K, 51, 51, t8),
                (MatrixKind::K, 51, 59, t9),
                (MatrixKind::K, 51, 63, t10),
                (MatrixKind::K, 55, 55, t1),
                (MatrixKind::K, 55, 68, t3),
                (MatrixKind::K, 55, 72, t3),
                (MatrixKind::K, 56, 56, t8),
                (MatrixKind::K, 56, 67, t9),
                (MatrixKind::K, 56, 71, t10),
                (MatrixKind::K, 59, 51, t9),
                (MatrixKind::K, 60, 50, t3),
                (MatrixKind::K, 60, 60, t2),
                (MatrixKind::K, 63, 51, t10),
                (MatrixKind::K, 64, 50, t3),
                (MatrixKind::K, 64, 64, t2),
                (MatrixKind::K, 67, 56, t9),
                (MatrixKind::K, 68, 55, t3),
                (MatrixKind::K, 68, 68, t2),
                (MatrixKind::K, 71, 56, t10),
                (MatrixKind::K, 72, 55, t3),
                (MatrixKind::K, 72, 72, t2),
                (MatrixKind::K, 87, 87, t1),
                (MatrixKind::K, 87, 97, t3),
                (MatrixKind::K, 87, 101, t3),
                (MatrixKind::K, 88, 88, t8),
                (MatrixKind::K, 88, 96, t9),
                (MatrixKind::K, 88, 100, t10),
                (MatrixKind::K, 92, 92, t1),
                (MatrixKind::K, 92, 105, t3),
                (MatrixKind::K, 92, 109, t3),
                (MatrixKind::K, 93, 93, t8),
                (MatrixKind::K, 93, 104, t9),
                (MatrixKind::K, 93, 108, t10),
                (MatrixKind::K, 96, 88, t9),
                (MatrixKind::K, 97, 87, t3),
                (MatrixKind::K, 97, 97, t2),
                (MatrixKind::K, 100, 88, t10),
                (MatrixKind::K, 101, 87, t3),
                (MatrixKind::K, 101, 101, t2),
                (MatrixKind::K, 104, 93, t9),
                (MatrixKind::K, 105, 92, t3),
                (MatrixKind::K, 105, 105, t2),
                (MatrixKind::K, 108, 93, t10),
                (MatrixKind::K, 109, 92, t3),
                (MatrixKind::K, 109, 109, t2),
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
                (MatrixKind::K, 48, 50, t0),
                (MatrixKind::K, 50, 48, t0),
                (MatrixKind::K, 50, 50, t2),
                (MatrixKind::K, 50, 58, t3),
                (MatrixKind::K, 50, 62, t3),
                (MatrixKind::K, 52, 52, t8),
                (MatrixKind::K, 52, 58, t10),
                (MatrixKind::K, 52, 61, t12),
                (MatrixKind::K, 52, 62, t9),
                (MatrixKind::K, 52, 65, t12),
                (MatrixKind::K, 53, 55, t0),
                (MatrixKind::K, 55, 53, t0),
                (MatrixKind::K, 55, 55, t2),
                (MatrixKind::K, 55, 66, t3),
                (MatrixKind::K, 55, 70, t3),
                (MatrixKind::K, 57, 57, t8),
                (MatrixKind::K, 57, 66, t10),
                (MatrixKind::K, 57, 69, t12),
                (MatrixKind::K, 57, 70, t9),
                (MatrixKind::K, 57, 73, t12),
                (MatrixKind::K, 58, 50, t3),
                (MatrixKind::K, 58, 52, t10),
                (MatrixKind::K, 61, 52, t12),
                (MatrixKind::K, 61, 61, t11),
                (MatrixKind::K, 62, 50, t3),
                (MatrixKind::K, 62, 52, t9),
                (MatrixKind::K, 65, 52, t12),
                (MatrixKind::K, 65, 65, t11),
                (MatrixKind::K, 66, 55, t3),
                (MatrixKind::K, 66, 57, t10),
                (MatrixKind::K, 69, 57, t12),
                (MatrixKind::K, 69, 69, t11),
                (MatrixKind::K, 70, 55, t3),
                (MatrixKind::K, 70, 57, t9),
                (MatrixKind::K, 73, 57, t12),
                (MatrixKind::K, 73, 73, t11),
                (MatrixKind::K, 85, 87, t0),
                (MatrixKind::K, 87, 85, t0),
                (MatrixKind::K, 87, 87, t2),
                (MatrixKind::K, 87, 95, t3),
                (MatrixKind::K, 87, 99, t3),
                (MatrixKind::K, 89, 89, t8),
                (MatrixKind::K, 89, 95, t10),
                (MatrixKind::K, 89, 98, t12),
                (MatrixKind::K, 89, 99, t9),
                (MatrixKind::K, 89, 102, t12),
                (MatrixKind::K, 90, 92, t0),
                (MatrixKind::K, 92, 90, t0),
                (MatrixKind::K, 92, 92, t2),
                (MatrixKind::K, 92, 103, t3),
                (MatrixKind::K, 92, 107, t3),
                (MatrixKind::K, 94, 94, t8),
                (MatrixKind::K, 94, 103, t10),
                (MatrixKind::K, 94, 106, t12),
                (MatrixKind::K, 94, 107, t9),
                (MatrixKind::K, 94, 110, t12),
                (MatrixKind::K, 95, 87, t3),
                (MatrixKind::K, 95, 89, t10),
                (MatrixKind::K, 98, 89, t12),
                (MatrixKind::K, 98, 98, t11),
                (MatrixKind::K, 99, 87, t3),
                (MatrixKind::K, 99, 89, t9),
                (MatrixKind::K, 102, 89, t12),
                (MatrixKind::K, 102, 102, t11),
                (MatrixKind::K, 103, 92, t3),
                (MatrixKind::K, 103, 94, t10),
                (MatrixKind::K, 106, 94, t12),
                (MatrixKind::K, 106, 106, t11),
                (MatrixKind::K, 107, 92, t3),
                (MatrixKind::K, 107, 94, t9),
                (MatrixKind::K, 110, 94, t12),
                (MatrixKind::K, 110, 110, t11),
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
                (MatrixKind::C, 50, 50, t1),
                (MatrixKind::C, 50, 60, t3),
                (MatrixKind::C, 50, 64, t3),
                (MatrixKind::C, 51, 51, t8),
                (MatrixKind::C, 51, 59, t9),
                (MatrixKind::C, 51, 63, t10),
                (MatrixKind::C, 55, 55, t1),
                (MatrixKind::C, 55, 68, t3),
                (MatrixKind::C, 55, 72, t3),
                (MatrixKind::C, 56, 56, t8),
                (MatrixKind::C, 56, 67, t9),
                (MatrixKind::C, 56, 71, t10),
                (MatrixKind::C, 59, 51, t9),
                (MatrixKind::C, 60, 50, t3),
                (MatrixKind::C, 60, 60, t2),
                (MatrixKind::C, 63, 51, t10),
                (MatrixKind::C, 64, 50, t3),
                (MatrixKind::C, 64, 64, t2),
                (MatrixKind::C, 67, 56, t9),
                (MatrixKind::C, 68, 55, t3),
                (MatrixKind::C, 68, 68, t2),
                (MatrixKind::C, 71, 56, t10),
                (MatrixKind::C, 72, 55, t3),
                (MatrixKind::C, 72, 72, t2),
                (MatrixKind::C, 87, 87, t1),
                (MatrixKind::C, 87, 97, t3),
                (MatrixKind::C, 87, 101, t3),
                (MatrixKind::C, 88, 88, t8),
                (MatrixKind::C, 88, 96, t9),
                (MatrixKind::C, 88, 100, t10),
                (MatrixKind::C, 92, 92, t1),
                (MatrixKind::C, 92, 105, t3),
                (MatrixKind::C, 92, 109, t3),
                (MatrixKind::C, 93, 93, t8),
                (MatrixKind::C, 93, 104, t9),
                (MatrixKind::C, 93, 108, t10),
                (MatrixKind::C, 96, 88, t9),
                (MatrixKind::C, 97, 87, t3),
                (MatrixKind::C, 97, 97, t2),
                (MatrixKind::C, 100, 88, t10),
                (MatrixKind::C, 101, 87, t3),
                (MatrixKind::C, 101, 101, t2),
                (MatrixKind::C, 104, 93, t9),
                (MatrixKind::C, 105, 92, t3),
                (MatrixKind::C, 105, 105, t2),
                (MatrixKind::C, 108, 93, t10),
                (MatrixKind::C, 109, 92, t3),
                (MatrixKind::C, 109, 109, t2),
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
                (MatrixKind::C, 48, 50, t0),
                (MatrixKind::C, 50, 48, t0),
                (MatrixKind::C, 50, 50, t2),
                (MatrixKind::C, 50, 58, t3),
                (MatrixKind::C, 50, 62, t3),
                (MatrixKind::C, 52, 52, t5),
                (MatrixKind::C, 52, 58, t7),
                (MatrixKind::C, 52, 62, t6),
                (MatrixKind::C, 53, 55, t0),
                (MatrixKind::C, 55, 53, t0),
                (MatrixKind::C, 55, 55, t2),
                (MatrixKind::C, 55, 66, t3),
                (MatrixKind::C, 55, 70, t3),
                (MatrixKind::C, 57, 57, t5),
                (MatrixKind::C, 57, 66, t7),
                (MatrixKind::C, 57, 70, t6),
                (MatrixKind::C, 58, 50, t3),
                (MatrixKind::C, 58, 52, t7),
                (MatrixKind::C, 62, 50, t3),
                (MatrixKind::C, 62, 52, t6),
                (MatrixKind::C, 66, 55, t3),
                (MatrixKind::C, 66, 57, t7),
                (MatrixKind::C, 70, 55, t3),
                (MatrixKind::C, 70, 57, t6),
                (MatrixKind::C, 85, 87, t0),
                (MatrixKind::C, 87, 85, t0),
                (MatrixKind::C, 87, 87, t2),
                (MatrixKind::C, 87, 95, t3),
                (MatrixKind::C, 87, 99, t3),
                (MatrixKind::C, 89, 89, t5),
                (MatrixKind::C, 89, 95, t7),
                (MatrixKind::C, 89, 99, t6),
                (MatrixKind::C, 90, 92, t0),
                (MatrixKind::C, 92, 90, t0),
                (MatrixKind::C, 92, 92, t2),
                (MatrixKind::C, 92, 103, t3),
                (MatrixKind::C, 92, 107, t3),
                (MatrixKind::C, 94, 94, t5),
                (MatrixKind::C, 94, 103, t7),
                (MatrixKind::C, 94, 107, t6),
                (MatrixKind::C, 95, 87, t3),
                (MatrixKind::C, 95, 89, t7),
                (MatrixKind::C, 99, 87, t3),
                (MatrixKind::C, 99, 89, t6),
                (MatrixKind::C, 103, 92, t3),
                (MatrixKind::C, 103, 94, t7),
                (MatrixKind::C, 107, 92, t3),
                (MatrixKind::C, 107, 94, t6),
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
        let t0 = 8.0 * p[16] * p[26];
        let t1 = 4.0 * p[16] * p[26];
        let t2 = -t1;
        let t3 = 8.0 * p[14] * p[26];
        let t4 = 4.0 * p[14] * p[26];
        let t5 = -t4;
        d.set(
            &[
                (MatrixKind::C, 2, 2, t0),
                (MatrixKind::C, 2, 7, t2),
                (MatrixKind::C, 2, 10, t2),
                (MatrixKind::C, 7, 2, t2),
                (MatrixKind::C, 7, 7, t1),
                (MatrixKind::C, 10, 2, t2),
                (MatrixKind::C, 10, 10, t1),
                (MatrixKind::C, 39, 39, t0),
                (MatrixKind::C, 39, 44, t2),
                (MatrixKind::C, 39, 47, t2),
                (MatrixKind::C, 44, 39, t2),
                (MatrixKind::C, 44, 44, t1),
                (MatrixKind::C, 47, 39, t2),
                (MatrixKind::C, 47, 47, t1),
                (MatrixKind::C, 76, 76, t0),
                (MatrixKind::C, 76, 81, t2),
                (MatrixKind::C, 76, 84, t2),
                (MatrixKind::C, 81, 76, t2),
                (MatrixKind::C, 81, 81, t1),
                (MatrixKind::C, 84, 76, t2),
                (MatrixKind::C, 84, 84, t1),
                (MatrixKind::K, 2, 2, t3),
                (MatrixKind::K, 2, 7, t5),
                (MatrixKind::K, 2, 10, t5),
                (MatrixKind::K, 7, 2, t5),
                (MatrixKind::K, 7, 7, t4),
                (MatrixKind::K, 10, 2, t5),
                (MatrixKind::K, 10, 10, t4),
                (MatrixKind::K, 39, 39, t3),
                (MatrixKind::K, 39, 44, t5),
                (MatrixKind::K, 39, 47, t5),
                (MatrixKind::K, 44, 39, t5),
                (MatrixKind::K, 44, 44, t4),
                (MatrixKind::K, 47, 39, t5),
                (MatrixKind::K, 47, 47, t4),
                (MatrixKind::K, 76, 76, t3),
                (MatrixKind::K, 76, 81, t5),
                (MatrixKind::K, 76, 84, t5),
                (MatrixKind::K, 81, 76, t5),
                (MatrixKind::K, 81, 81, t4),
                (MatrixKind::K, 84, 76, t5),
                (MatrixKind::K, 84, 84, t4),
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
        let t2 = 8.0 * p[19] * p[27];
        let t3 = 4.0 * p[19] * p[27];
        let t4 = -t3;
        let t5 = 8.0 * p[18] * p[27];
        let t6 = -t5;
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
                (MatrixKind::C, 44, 44, t0),
                (MatrixKind::C, 44, 50, t1),
                (MatrixKind::C, 47, 47, t0),
                (MatrixKind::C, 47, 55, t1),
                (MatrixKind::C, 50, 44, t1),
                (MatrixKind::C, 50, 50, t0),
                (MatrixKind::C, 55, 47, t1),
                (MatrixKind::C, 55, 55, t0),
                (MatrixKind::C, 81, 81, t0),
                (MatrixKind::C, 81, 87, t1),
                (MatrixKind::C, 84, 84, t0),
                (MatrixKind::C, 84, 92, t1),
                (MatrixKind::C, 87, 81, t1),
                (MatrixKind::C, 87, 87, t0),
                (MatrixKind::C, 92, 84, t1),
                (MatrixKind::C, 92, 92, t0),
                (MatrixKind::K, 4, 4, t2),
                (MatrixKind::K, 4, 15, t4),
                (MatrixKind::K, 4, 20, t4),
                (MatrixKind::K, 7, 7, t5),
                (MatrixKind::K, 7, 13, t6),
                (MatrixKind::K, 10, 10, t5),
                (MatrixKind::K, 10, 18, t6),
                (MatrixKind::K, 13, 7, t6),
                (MatrixKind::K, 13, 13, t5),
                (MatrixKind::K, 15, 4, t4),
                (MatrixKind::K, 15, 15, t3),
                (MatrixKind::K, 18, 10, t6),
                (MatrixKind::K, 18, 18, t5),
                (MatrixKind::K, 20, 4, t4),
                (MatrixKind::K, 20, 20, t3),
                (MatrixKind::K, 41, 41, t2),
                (MatrixKind::K, 41, 52, t4),
                (MatrixKind::K, 41, 57, t4),
                (MatrixKind::K, 44, 44, t5),
                (MatrixKind::K, 44, 50, t6),
                (MatrixKind::K, 47, 47, t5),
                (MatrixKind::K, 47, 55, t6),
                (MatrixKind::K, 50, 44, t6),
                (MatrixKind::K, 50, 50, t5),
                (MatrixKind::K, 52, 41, t4),
                (MatrixKind::K, 52, 52, t3),
                (MatrixKind::K, 55, 47, t6),
                (MatrixKind::K, 55, 55, t5),
                (MatrixKind::K, 57, 41, t4),
                (MatrixKind::K, 57, 57, t3),
                (MatrixKind::K, 78, 78, t2),
                (MatrixKind::K, 78, 89, t4),
                (MatrixKind::K, 78, 94, t4),
                (MatrixKind::K, 81, 81, t5),
                (MatrixKind::K, 81, 87, t6),
                (MatrixKind::K, 84, 84, t5),
                (MatrixKind::K, 84, 92, t6),
                (MatrixKind::K, 87, 81, t6),
                (MatrixKind::K, 87, 87, t5),
                (MatrixKind::K, 89, 78, t4),
                (MatrixKind::K, 89, 89, t3),
                (MatrixKind::K, 92, 84, t6),
                (MatrixKind::K, 92, 92, t5),
                (MatrixKind::K, 94, 78, t4),
                (MatrixKind::K, 94, 94, t3),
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
                (MatrixKind::C, 50, 50, t0),
                (MatrixKind::C, 50, 60, t2),
                (MatrixKind::C, 50, 64, t2),
                (MatrixKind::C, 55, 55, t0),
                (MatrixKind::C, 55, 68, t2),
                (MatrixKind::C, 55, 72, t2),
                (MatrixKind::C, 60, 50, t2),
                (MatrixKind::C, 60, 60, t1),
                (MatrixKind::C, 64, 50, t2),
                (MatrixKind::C, 64, 64, t1),
                (MatrixKind::C, 68, 55, t2),
                (MatrixKind::C, 68, 68, t1),
                (MatrixKind::C, 72, 55, t2),
                (MatrixKind::C, 72, 72, t1),
                (MatrixKind::C, 87, 87, t0),
                (MatrixKind::C, 87, 97, t2),
                (MatrixKind::C, 87, 101, t2),
                (MatrixKind::C, 92, 92, t0),
                (MatrixKind::C, 92, 105, t2),
                (MatrixKind::C, 92, 109, t2),
                (MatrixKind::C, 97, 87, t2),
                (MatrixKind::C, 97, 97, t1),
                (MatrixKind::C, 101, 87, t2),
                (MatrixKind::C, 101, 101, t1),
                (MatrixKind::C, 105, 92, t2),
                (MatrixKind::C, 105, 105, t1),
                (MatrixKind::C, 109, 92, t2),
                (MatrixKind::C, 109, 109, t1),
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
                (MatrixKind::K, 50, 50, t3),
                (MatrixKind::K, 50, 60, t5),
                (MatrixKind::K, 50, 64, t5),
                (MatrixKind::K, 52, 52, t6),
                (MatrixKind::K, 52, 61, t8),
                (MatrixKind::K, 52, 65, t8),
                (MatrixKind::K, 55, 55, t3),
                (MatrixKind::K, 55, 68, t5),
                (MatrixKind::K, 55, 72, t5),
                (MatrixKind::K, 57, 57, t6),
                (MatrixKind::K, 57, 69, t8),
                (MatrixKind::K, 57, 73, t8),
                (MatrixKind::K, 60, 50, t5),
                (MatrixKind::K, 60, 60, t4),
                (MatrixKind::K, 61, 52, t8),
                (MatrixKind::K, 61, 61, t7),
                (MatrixKind::K, 64, 50, t5),
                (MatrixKind::K, 64, 64, t4),
                (MatrixKind::K, 65, 52, t8),
                (MatrixKind::K, 65, 65, t7),
                (MatrixKind::K, 68, 55, t5),
                (MatrixKind::K, 68, 68, t4),
                (MatrixKind::K, 69, 57, t8),
                (MatrixKind::K, 69, 69, t7),
                (MatrixKind::K, 72, 55, t5),
                (MatrixKind::K, 72, 72, t4),
                (MatrixKind::K, 73, 57, t8),
                (MatrixKind::K, 73, 73, t7),
                (MatrixKind::K, 87, 87, t3),
                (MatrixKind::K, 87, 97, t5),
                (MatrixKind::K, 87, 101, t5),
                (MatrixKind::K, 89, 89, t6),
                (MatrixKind::K, 89, 98, t8),
                (MatrixKind::K, 89, 102, t8),
                (MatrixKind::K, 92, 92, t3),
                (MatrixKind::K, 92, 105, t5),
                (MatrixKind::K, 92, 109, t5),
                (MatrixKind::K, 94, 94, t6),
                (MatrixKind::K, 94, 106, t8),
                (MatrixKind::K, 94, 110, t8),
                (MatrixKind::K, 97, 87, t5),
                (MatrixKind::K, 97, 97, t4),
                (MatrixKind::K, 98, 89, t8),
                (MatrixKind::K, 98, 98, t7),
                (MatrixKind::K, 101, 87, t5),
                (MatrixKind::K, 101, 101, t4),
                (MatrixKind::K, 102, 89, t8),
                (MatrixKind::K, 102, 102, t7),
                (MatrixKind::K, 105, 92, t5),
                (MatrixKind::K, 105, 105, t4),
                (MatrixKind::K, 106, 94, t8),
                (MatrixKind::K, 106, 106, t7),
                (MatrixKind::K, 109, 92, t5),
                (MatrixKind::K, 109, 109, t4),
                (MatrixKind::K, 110, 94, t8),
                (MatrixKind::K, 110, 110, t7),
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
        let t1 = 8.0 * p[17] * p[29];
        let t2 = -(2.0 * p[17]);
        let t3 = 4.0 * p[15];
        let t4 = 8.0 * p[15] * p[29];
        let t5 = -(2.0 * p[15]);
        d.set(
            &[
                (MatrixKind::C, 0, 2, t0),
                (MatrixKind::C, 2, 0, t0),
                (MatrixKind::C, 2, 2, t1),
                (MatrixKind::C, 2, 5, t2),
                (MatrixKind::C, 2, 8, t2),
                (MatrixKind::C, 5, 2, t2),
                (MatrixKind::C, 8, 2, t2),
                (MatrixKind::C, 37, 39, t0),
                (MatrixKind::C, 39, 37, t0),
                (MatrixKind::C, 39, 39, t1),
                (MatrixKind::C, 39, 42, t2),
                (MatrixKind::C, 39, 45, t2),
                (MatrixKind::C, 42, 39, t2),
                (MatrixKind::C, 45, 39, t2),
                (MatrixKind::C, 74, 76, t0),
                (MatrixKind::C, 76, 74, t0),
                (MatrixKind::C, 76, 76, t1),
                (MatrixKind::C, 76, 79, t2),
                (MatrixKind::C, 76, 82, t2),
                (MatrixKind::C, 79, 76, t2),
                (MatrixKind::C, 82, 76, t2),
                (MatrixKind::K, 0, 2, t3),
                (MatrixKind::K, 2, 0, t3),
                (MatrixKind::K, 2, 2, t4),
                (MatrixKind::K, 2, 5, t5),
                (MatrixKind::K, 2, 8, t5),
                (MatrixKind::K, 5, 2, t5),
                (MatrixKind::K, 8, 2, t5),
                (MatrixKind::K, 37, 39, t3),
                (MatrixKind::K, 39, 37, t3),
                (MatrixKind::K, 39, 39, t4),
                (MatrixKind::K, 39, 42, t5),
                (MatrixKind::K, 39, 45, t5),
                (MatrixKind::K, 42, 39, t5),
                (MatrixKind::K, 45, 39, t5),
                (MatrixKind::K, 74, 76, t3),
                (MatrixKind::K, 76, 74, t3),
                (MatrixKind::K, 76, 76, t4),
                (MatrixKind::K, 76, 79, t5),
                (MatrixKind::K, 76, 82, t5),
                (MatrixKind::K, 79, 76, t5),
                (MatrixKind::K, 82, 76, t5),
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
                (MatrixKind::C, 42, 50, t0),
                (MatrixKind::C, 45, 55, t0),
                (MatrixKind::C, 48, 50, t1),
                (MatrixKind::C, 50, 42, t0),
                (MatrixKind::C, 50, 48, t1),
                (MatrixKind::C, 50, 50, t2),
                (MatrixKind::C, 53, 55, t1),
                (MatrixKind::C, 55, 45, t0),
                (MatrixKind::C, 55, 53, t1),
                (MatrixKind::C, 55, 55, t2),
                (MatrixKind::C, 79, 87, t0),
                (MatrixKind::C, 82, 92, t0),
                (MatrixKind::C, 85, 87, t1),
                (MatrixKind::C, 87, 79, t0),
                (MatrixKind::C, 87, 85, t1),
                (MatrixKind::C, 87, 87, t2),
                (MatrixKind::C, 90, 92, t1),
                (MatrixKind::C, 92, 82, t0),
                (MatrixKind::C, 92, 90, t1),
                (MatrixKind::C, 92, 92, t2),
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
                (MatrixKind::K, 42, 50, t3),
                (MatrixKind::K, 45, 55, t3),
                (MatrixKind::K, 48, 50, t4),
                (MatrixKind::K, 50, 42, t3),
                (MatrixKind::K, 50, 48, t4),
                (MatrixKind::K, 50, 50, t5),
                (MatrixKind::K, 53, 55, t4),
                (MatrixKind::K, 55, 45, t3),
                (MatrixKind::K, 55, 53, t4),
                (MatrixKind::K, 55, 55, t5),
                (MatrixKind::K, 79, 87, t3),
                (MatrixKind::K, 82, 92, t3),
                (MatrixKind::K, 85, 87, t4),
                (MatrixKind::K, 87, 79, t3),
                (MatrixKind::K, 87, 85, t4),
                (MatrixKind::K, 87, 87, t5),
                (MatrixKind::K, 90, 92, t4),
                (MatrixKind::K, 92, 82, t3),
                (MatrixKind::K, 92, 90, t4),
                (MatrixKind::K, 92, 92, t5),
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
                (MatrixKind::C, 48, 50, t0),
                (MatrixKind::C, 50, 48, t0),
                (MatrixKind::C, 50, 50, t1),
                (MatrixKind::C, 50, 58, t2),
                (MatrixKind::C, 50, 62, t2),
                (MatrixKind::C, 53, 55, t0),
                (MatrixKind::C, 55, 53, t0),
                (MatrixKind::C, 55, 55, t1),
                (MatrixKind::C, 55, 66, t2),
                (MatrixKind::C, 55, 70, t2),
                (MatrixKind::C, 58, 50, t2),
                (MatrixKind::C, 62, 50, t2),
                (MatrixKind::C, 66, 55, t2),
                (MatrixKind::C, 70, 55, t2),
                (MatrixKind::C, 85, 87, t0),
                (MatrixKind::C, 87, 85, t0),
                (MatrixKind::C, 87, 87, t1),
                (MatrixKind::C, 87, 95, t2),
                (MatrixKind::C, 87, 99, t2),
                (MatrixKind::C, 90, 92, t0),
                (MatrixKind::C, 92, 90, t0),
                (MatrixKind::C, 92, 92, t1),
                (MatrixKind::C, 92, 103, t2),
                (MatrixKind::C, 92, 107, t2),
                (MatrixKind::C, 95, 87, t2),
                (MatrixKind::C, 99, 87, t2),
                (MatrixKind::C, 103, 92, t2),
                (MatrixKind::C, 107, 92, t2),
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
                (MatrixKind::K, 48, 50, t3),
                (MatrixKind::K, 50, 48, t3),
                (MatrixKind::K, 50, 50, t4),
                (MatrixKind::K, 50, 58, t5),
                (MatrixKind::K, 50, 62, t5),
                (MatrixKind::K, 53, 55, t3),
                (MatrixKind::K, 55, 53, t3),
                (MatrixKind::K, 55, 55, t4),
                (MatrixKind::K, 55, 66, t5),
                (MatrixKind::K, 55, 70, t5),
                (MatrixKind::K, 58, 50, t5),
                (MatrixKind::K, 62, 50, t5),
                (MatrixKind::K, 66, 55, t5),
                (MatrixKind::K, 70, 55, t5),
                (MatrixKind::K, 85, 87, t3),
                (MatrixKind::K, 87, 85, t3),
                (MatrixKind::K, 87, 87, t4),
                (MatrixKind::K, 87, 95, t5),
                (MatrixKind::K, 87, 99, t5),
                (MatrixKind::K, 90, 92, t3),
                (MatrixKind::K, 92, 90, t3),
                (MatrixKind::K, 92, 92, t4),
                (MatrixKind::K, 92, 103, t5),
                (MatrixKind::K, 92, 107, t5),
                (MatrixKind::K, 95, 87, t5),
                (MatrixKind::K, 99, 87, t5),
                (MatrixKind::K, 103, 92, t5),
                (MatrixKind::K, 107, 92, t5),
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
        let t0 = 8.0 * p[16] * p[32];
        let t1 = 2.0 * p[16];
        let t2 = -t1;
        let t3 = 8.0 * p[17] * p[32];
        let t4 = 2.0 * p[17];
        let t5 = -t4;
        let t6 = 8.0 * p[14] * p[32];
        let t7 = 2.0 * p[14];
        let t8 = -t7;
        let t9 = 8.0 * p[15] * p[32];
        let t10 = 2.0 * p[15];
        let t11 = -t10;
        d.set(
            &[
                (MatrixKind::C, 3, 3, t0),
                (MatrixKind::C, 3, 6, t1),
                (MatrixKind::C, 3, 9, t2),
                (MatrixKind::C, 4, 4, t3),
                (MatrixKind::C, 4, 5, t5),
                (MatrixKind::C, 4, 8, t4),
                (MatrixKind::C, 5, 4, t5),
                (MatrixKind::C, 6, 3, t1),
                (MatrixKind::C, 8, 4, t4),
                (MatrixKind::C, 9, 3, t2),
                (MatrixKind::C, 40, 40, t0),
                (MatrixKind::C, 40, 43, t1),
                (MatrixKind::C, 40, 46, t2),
                (MatrixKind::C, 41, 41, t3),
                (MatrixKind::C, 41, 42, t5),
                (MatrixKind::C, 41, 45, t4),
                (MatrixKind::C, 42, 41, t5),
                (MatrixKind::C, 43, 40, t1),
                (MatrixKind::C, 45, 41, t4),
                (MatrixKind::C, 46, 40, t2),
                (MatrixKind::C, 77, 77, t0),
                (MatrixKind::C, 77, 80, t1),
                (MatrixKind::C, 77, 83, t2),
                (MatrixKind::C, 78, 78, t3),
                (MatrixKind::C, 78, 79, t5),
                (MatrixKind::C, 78, 82, t4),
                (MatrixKind::C, 79, 78, t5),
                (MatrixKind::C, 80, 77, t1),
                (MatrixKind::C, 82, 78, t4),
                (MatrixKind::C, 83, 77, t2),
                (MatrixKind::K, 3, 3, t6),
                (MatrixKind::K, 3, 6, t7),
                (MatrixKind::K, 3, 9, t8),
                (MatrixKind::K, 4, 4, t9),
                (MatrixKind::K, 4, 5, t11),
                (MatrixKind::K, 4, 8, t10),
                (MatrixKind::K, 5, 4, t11),
                (MatrixKind::K, 6, 3, t7),
                (MatrixKind::K, 8, 4, t10),
                (MatrixKind::K, 9, 3, t8),
                (MatrixKind::K, 40, 40, t6),
                (MatrixKind::K, 40, 43, t7),
                (MatrixKind::K, 40, 46, t8),
                (MatrixKind::K, 41, 41, t9),
                (MatrixKind::K, 41, 42, t11),
                (MatrixKind::K, 41, 45, t10),
                (MatrixKind::K, 42, 41, t11),
                (MatrixKind::K, 43, 40, t7),
                (MatrixKind::K, 45, 41, t10),
                (MatrixKind::K, 46, 40, t8),
                (MatrixKind::K, 77, 77, t6),
                (MatrixKind::K, 77, 80, t7),
                (MatrixKind::K, 77, 83, t8),
                (MatrixKind::K, 78, 78, t9),
                (MatrixKind::K, 78, 79, t11),
                (MatrixKind::K, 78, 82, t10),
                (MatrixKind::K, 79, 78, t11),
                (MatrixKind::K, 80, 77, t7),
                (MatrixKind::K, 82, 78, t10),
                (MatrixKind::K, 83, 77, t8),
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
                (MatrixKind::C, 51, 51, t0),
                (MatrixKind::C, 51, 59, t1),
                (MatrixKind::C, 51, 63, t2),
                (MatrixKind::C, 52, 52, t3),
                (MatrixKind::C, 52, 58, t5),
                (MatrixKind::C, 52, 62, t4),
                (MatrixKind::C, 56, 56, t0),
                (MatrixKind::C, 56, 67, t1),
                (MatrixKind::C, 56, 71, t2),
                (MatrixKind::C, 57, 57, t3),
                (MatrixKind::C, 57, 66, t5),
                (MatrixKind::C, 57, 70, t4),
                (MatrixKind::C, 58, 52, t5),
                (MatrixKind::C, 59, 51, t1),
                (MatrixKind::C, 62, 52, t4),
                (MatrixKind::C, 63, 51, t2),
                (MatrixKind::C, 66, 57, t5),
                (MatrixKind::C, 67, 56, t1),
                (MatrixKind::C, 70, 57, t4),
                (MatrixKind::C, 71, 56, t2),
                (MatrixKind::C, 88, 88, t0),
                (MatrixKind::C, 88, 96, t1),
                (MatrixKind::C, 88, 100, t2),
                (MatrixKind::C, 89, 89, t3),
                (MatrixKind::C, 89, 95, t5),
                (MatrixKind::C, 89, 99, t4),
                (MatrixKind::C, 93, 93, t0),
                (MatrixKind::C, 93, 104, t1),
                (MatrixKind::C, 93, 108, t2),
                (MatrixKind::C, 94, 94, t3),
                (MatrixKind::C, 94, 103, t5),
                (MatrixKind::C, 94, 107, t4),
                (MatrixKind::C, 95, 89, t5),
                (MatrixKind::C, 96, 88, t1),
                (MatrixKind::C, 99, 89, t4),
                (MatrixKind::C, 100, 88, t2),
                (MatrixKind::C, 103, 94, t5),
                (MatrixKind::C, 104, 93, t1),
                (MatrixKind::C, 107, 94, t4),
                (MatrixKind::C, 108, 93, t2),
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
                (MatrixKind::K, 51, 51, t6),
                (MatrixKind::K, 51, 59, t7),
                (MatrixKind::K, 51, 63, t8),
                (MatrixKind::K, 52, 52, t9),
                (MatrixKind::K, 52, 58, t11),
                (MatrixKind::K, 52, 62, t10),
                (MatrixKind::K, 56, 56, t6),
                (MatrixKind::K, 56, 67, t7),
                (MatrixKind::K, 56, 71, t8),
                (MatrixKind::K, 57, 57, t9),
                (MatrixKind::K, 57, 66, t11),
                (MatrixKind::K, 57, 70, t10),
                (MatrixKind::K, 58, 52, t11),
                (MatrixKind::K, 59, 51, t7),
                (MatrixKind::K, 62, 52, t10),
                (MatrixKind::K, 63, 51, t8),
                (MatrixKind::K, 66, 57, t11),
                (MatrixKind::K, 67, 56, t7),
                (MatrixKind::K, 70, 57, t10),
                (MatrixKind::K, 71, 56, t8),
                (MatrixKind::K, 88, 88, t6),
                (MatrixKind::K, 88, 96, t7),
                (MatrixKind::K, 88, 100, t8),
                (MatrixKind::K, 89, 89, t9),
                (MatrixKind::K, 89, 95, t11),
                (MatrixKind::K, 89, 99, t10),
                (MatrixKind::K, 93, 93, t6),
                (MatrixKind::K, 93, 104, t7),
                (MatrixKind::K, 93, 108, t8),
                (MatrixKind::K, 94, 94, t9),
                (MatrixKind::K, 94, 103, t11),
                (MatrixKind::K, 94, 107, t10),
                (MatrixKind::K, 95, 89, t11),
                (MatrixKind::K, 96, 88, t7),
                (MatrixKind::K, 99, 89, t10),
                (MatrixKind::K, 100, 88, t8),
                (MatrixKind::K, 103, 94, t11),
                (MatrixKind::K, 104, 93, t7),
                (MatrixKind::K, 107, 94, t10),
                (MatrixKind::K, 108, 93, t8),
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
                (MatrixKind::C, 51, 51, t0),
                (MatrixKind::C, 56, 56, t0),
                (MatrixKind::C, 88, 88, t0),
                (MatrixKind::C, 93, 93, t0),
                (MatrixKind::K, 14, 14, t1),
                (MatrixKind::K, 19, 19, t1),
                (MatrixKind::K, 51, 51, t1),
                (MatrixKind::K, 56, 56, t1),
                (MatrixKind::K, 88, 88, t1),
                (MatrixKind::K, 93, 93, t1),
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
        let t0 = 1.0 / f64::powi(p[52], 1);
        let t1 = 1.0 / f64::powi(p[53], 1);
        let t2 = 1.0 / f64::powi(p[54], 1);
        let t3 = t0 + t1 + t2;
        let t4 = 4.0 * p[35] / t3;
        let t5 = 4.0 * p[35] * p[40] / p[41];
        let t6 = -p[3] * p[36] * p[43] / f64::powi(p[35], 2)
            - p[1] * p[36] * p[43] / 2.0 / f64::powi(p[35], 2)
            - p[2] * p[36] * p[43] / 2.0 / f64::powi(p[35], 2)
            - p[0] * p[36] * p[43] / 4.0 / f64::powi(p[35], 2);
        let t7 = 1.0 / f64::powi(p[49], 1);
        let t8 = 1.0 / f64::powi(p[50], 1);
        let t9 = 1.0 / f64::powi(p[51], 1);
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
                (MatrixKind::C, 60, 60, t4),
                (MatrixKind::C, 61, 61, t5),
                (MatrixKind::C, 64, 64, t4),
                (MatrixKind::C, 65, 65, t5),
                (MatrixKind::C, 68, 68, t4),
                (MatrixKind::C, 69, 69, t5),
                (MatrixKind::C, 72, 72, t4),
                (MatrixKind::C, 73, 73, t5),
                (MatrixKind::C, 97, 97, t4),
                (MatrixKind::C, 98, 98, t5),
                (MatrixKind::C, 101, 101, t4),
                (MatrixKind::C, 102, 102, t5),
                (MatrixKind::C, 105, 105, t4),
                (MatrixKind::C, 106, 106, t5),
                (MatrixKind::C, 109, 109, t4),
                (MatrixKind::C, 110, 110, t5),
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
                (MatrixKind::K, 58, 58, t6),
                (MatrixKind::K, 60, 60, t11),
                (MatrixKind::K, 61, 58, t12),
                (MatrixKind::K, 61, 61, t13),
                (MatrixKind::K, 62, 62, t6),
                (MatrixKind::K, 64, 64, t11),
                (MatrixKind::K, 65, 62, t12),
                (MatrixKind::K, 65, 65, t13),
                (MatrixKind::K, 66, 66, t6),
                (MatrixKind::K, 68, 68, t11),
                (MatrixKind::K, 69, 66, t12),
                (MatrixKind::K, 69, 69, t13),
                (MatrixKind::K, 70, 70, t6),
                (MatrixKind::K, 72, 72, t11),
                (MatrixKind::K, 73, 70, t12),
                (MatrixKind::K, 73, 73, t13),
                (MatrixKind::K, 95, 95, t6),
                (MatrixKind::K, 97, 97, t11),
                (MatrixKind::K, 98, 95, t12),
                (MatrixKind::K, 98, 98, t13),
                (MatrixKind::K, 99, 99, t6),
                (MatrixKind::K, 101, 101, t11),
                (MatrixKind::K, 102, 99, t12),
                (MatrixKind::K, 102, 102, t13),
                (MatrixKind::K, 103, 103, t6),
                (MatrixKind::K, 105, 105, t11),
                (MatrixKind::K, 106, 103, t12),
                (MatrixKind::K, 106, 106, t13),
                (MatrixKind::K, 107, 107, t6),
                (MatrixKind::K, 109, 109, t11),
                (MatrixKind::K, 110, 107, t12),
                (MatrixKind::K, 110, 110, t13),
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
                (MatrixKind::Ku, 58, 20, t6),
                (MatrixKind::Ku, 60, 12, t14),
                (MatrixKind::Ku, 60, 13, t15),
                (MatrixKind::Ku, 61, 20, t12),
                (MatrixKind::Ku, 62, 21, t6),
                (MatrixKind::Ku, 64, 14, t14),
                (MatrixKind::Ku, 64, 15, t15),
                (MatrixKind::Ku, 65, 21, t12),
                (MatrixKind::Ku, 66, 22, t6),
                (MatrixKind::Ku, 68, 16, t14),
                (MatrixKind::Ku, 68, 17, t15),
                (MatrixKind::Ku, 69, 22, t12),
                (MatrixKind::Ku, 70, 23, t6),
                (MatrixKind::Ku, 72, 18, t14),
                (MatrixKind::Ku, 72, 19, t15),
                (MatrixKind::Ku, 73, 23, t12),
                (MatrixKind::Ku, 95, 32, t6),
                (MatrixKind::Ku, 97, 24, t14),
                (MatrixKind::Ku, 97, 25, t15),
                (MatrixKind::Ku, 98, 32, t12),
                (MatrixKind::Ku, 99, 33, t6),
                (MatrixKind::Ku, 101, 26, t14),
                (MatrixKind::Ku, 101, 27, t15),
                (MatrixKind::Ku, 102, 33, t12),
                (MatrixKind::Ku, 103, 34, t6),
                (MatrixKind::Ku, 105, 28, t14),
                (MatrixKind::Ku, 105, 29, t15),
                (MatrixKind::Ku, 106, 34, t12),
                (MatrixKind::Ku, 107, 35, t6),
                (MatrixKind::Ku, 109, 30, t14),
                (MatrixKind::Ku, 109, 31, t15),
                (MatrixKind::Ku, 110, 35, t12),
                (MatrixKind::Cu, 23, 0, t16),
                (MatrixKind::Cu, 23, 1, t17),
                (MatrixKind::Cu, 27, 2, t16),
                (MatrixKind::Cu, 27, 3, t17),
                (MatrixKind::Cu, 31, 4, t16),
                (MatrixKind::Cu, 31, 5, t17),
                (MatrixKind::Cu, 35, 6, t16),
                (MatrixKind::Cu, 35, 7, t17),
                (MatrixKind::Cu, 60, 12, t16),
                (MatrixKind::Cu, 60, 13, t17),
                (MatrixKind::Cu, 64, 14, t16),
                (MatrixKind::Cu, 64, 15, t17),
                (MatrixKind::Cu, 68, 16, t16),
                (MatrixKind::Cu, 68, 17, t17),
                (MatrixKind::Cu, 72, 18, t16),
                (MatrixKind::Cu, 72, 19, t17),
                (MatrixKind::Cu, 97, 24, t16),
                (MatrixKind::Cu, 97, 25, t17),
                (MatrixKind::Cu, 101, 26, t16),
                (MatrixKind::Cu, 101, 27, t17),
                (MatrixKind::Cu, 105, 28, t16),
                (MatrixKind::Cu, 105, 29, t17),
                (MatrixKind::Cu, 109, 30, t16),
                (MatrixKind::Cu, 109, 31, t17),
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
                (MatrixKind::K, 58, 58, t4),
                (MatrixKind::K, 61, 58, t5),
                (MatrixKind::K, 61, 61, t6),
                (MatrixKind::K, 62, 62, t4),
                (MatrixKind::K, 65, 62, t5),
                (MatrixKind::K, 65, 65, t6),
                (MatrixKind::K, 66, 66, t4),
                (MatrixKind::K, 69, 66, t5),
                (MatrixKind::K, 69, 69, t6),
                (MatrixKind::K, 70, 70, t4),
                (MatrixKind::K, 73, 70, t5),
                (MatrixKind::K, 73, 73, t6),
                (MatrixKind::K, 95, 95, t4),
                (MatrixKind::K, 98, 95, t5),
                (MatrixKind::K, 98, 98, t6),
                (MatrixKind::K, 99, 99, t4),
                (MatrixKind::K, 102, 99, t5),
                (MatrixKind::K, 102, 102, t6),
                (MatrixKind::K, 103, 103, t4),
                (MatrixKind::K, 106, 103, t5),
                (MatrixKind::K, 106, 106, t6),
                (MatrixKind::K, 107, 107, t4),
                (MatrixKind::K, 110, 107, t5),
                (MatrixKind::K, 110, 110, t6),
                (MatrixKind::Ku, 21, 8, t4),
                (MatrixKind::Ku, 24, 8, t5),
                (MatrixKind::Ku, 25, 9, t4),
                (MatrixKind::Ku, 28, 9, t5),
                (MatrixKind::Ku, 29, 10, t4),
                (MatrixKind::Ku, 32, 10, t5),
                (MatrixKind::Ku, 33, 11, t4),
                (MatrixKind::Ku, 36, 11, t5),
                (MatrixKind::Ku, 58, 20, t4),
                (MatrixKind::Ku, 61, 20, t5),
                (MatrixKind::Ku, 62, 21, t4),
                (MatrixKind::Ku, 65, 21, t5),
                (MatrixKind::Ku, 66, 22, t4),
                (MatrixKind::Ku, 69, 22, t5),
                (MatrixKind::Ku, 70, 23, t4),
                (MatrixKind::Ku, 73, 23, t5),
                (MatrixKind::Ku, 95, 32, t4),
                (MatrixKind::Ku, 98, 32, t5),
                (MatrixKind::Ku, 99, 33, t4),
                (MatrixKind::Ku, 102, 33, t5),
                (MatrixKind::Ku, 103, 34, t4),
                (MatrixKind::Ku, 106, 34, t5),
                (MatrixKind::Ku, 107, 35, t4),
                (MatrixKind::Ku, 110, 35, t5),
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
                (MatrixKind::C, 58, 58, t0),
                (MatrixKind::C, 62, 62, t0),
                (MatrixKind::C, 66, 66, t0),
                (MatrixKind::C, 70, 70, t0),
                (MatrixKind::C, 95, 95, t0),
                (MatrixKind::C, 99, 99, t0),
                (MatrixKind::C, 103, 103, t0),
                (MatrixKind::C, 107, 107, t0),
                (MatrixKind::Cu, 21, 8, t0),
                (MatrixKind::Cu, 25, 9, t0),
                (MatrixKind::Cu, 29, 10, t0),
                (MatrixKind::Cu, 33, 11, t0),
                (MatrixKind::Cu, 58, 20, t0),
                (MatrixKind::Cu, 62, 21, t0),
                (MatrixKind::Cu, 66, 22, t0),
                (MatrixKind::Cu, 70, 23, t0),
                (MatrixKind::Cu, 95, 32, t0),
                (MatrixKind::Cu, 99, 33, t0),
                (MatrixKind::Cu, 103, 34, t0),
                (MatrixKind::Cu, 107, 35, t0),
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
                (MatrixKind::C, 58, 61, t0),
                (MatrixKind::C, 61, 58, t1),
                (MatrixKind::C, 62, 65, t0),
                (MatrixKind::C, 65, 62, t1),
                (MatrixKind::C, 66, 69, t0),
                (MatrixKind::C, 69, 66, t1),
                (MatrixKind::C, 70, 73, t0),
                (MatrixKind::C, 73, 70, t1),
                (MatrixKind::C, 95, 98, t0),
                (MatrixKind::C, 98, 95, t1),
                (MatrixKind::C, 99, 102, t0),
                (MatrixKind::C, 102, 99, t1),
                (MatrixKind::C, 103, 106, t0),
                (MatrixKind::C, 106, 103, t1),
                (MatrixKind::C, 107, 110, t0),
                (MatrixKind::C, 110, 107, t1),
                (MatrixKind::Cu, 24, 8, t1),
                (MatrixKind::Cu, 28, 9, t1),
                (MatrixKind::Cu, 32, 10, t1),
                (MatrixKind::Cu, 36, 11, t1),
                (MatrixKind::Cu, 61, 20, t1),
                (MatrixKind::Cu, 65, 21, t1),
                (MatrixKind::Cu, 69, 22, t1),
                (MatrixKind::Cu, 73, 23, t1),
                (MatrixKind::Cu, 98, 32, t1),
                (MatrixKind::Cu, 102, 33, t1),
                (MatrixKind::Cu, 106, 34, t1),
                (MatrixKind::Cu, 110, 35, t1),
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
                (MatrixKind::C, 61, 61, t0),
                (MatrixKind::C, 65, 65, t0),
                (MatrixKind::C, 69, 69, t0),
                (MatrixKind::C, 73, 73, t0),
                (MatrixKind::C, 98, 98, t0),
                (MatrixKind::C, 102, 102, t0),
                (MatrixKind::C, 106, 106, t0),
                (MatrixKind::C, 110, 110, t0),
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
                (MatrixKind::C, 61, 61, t1),
                (MatrixKind::C, 65, 65, t1),
                (MatrixKind::C, 69, 69, t1),
                (MatrixKind::C, 73, 73, t1),
                (MatrixKind::C, 98, 98, t1),
                (MatrixKind::C, 102, 102, t1),
                (MatrixKind::C, 106, 106, t1),
                (MatrixKind::C, 110, 110, t1),
                (MatrixKind::K, 24, 21, t2),
                (MatrixKind::K, 28, 25, t2),
                (MatrixKind::K, 32, 29, t2),
                (MatrixKind::K, 36, 33, t2),
                (MatrixKind::K, 61, 58, t2),
                (MatrixKind::K, 65, 62, t2),
                (MatrixKind::K, 69, 66, t2),
                (MatrixKind::K, 73, 70, t2),
                (MatrixKind::K, 98, 95, t2),
                (MatrixKind::K, 102, 99, t2),
                (MatrixKind::K, 106, 103, t2),
                (MatrixKind::K, 110, 107, t2),
                (MatrixKind::Ku, 24, 8, t2),
                (MatrixKind::Ku, 28, 9, t2),
                (MatrixKind::Ku, 32, 10, t2),
                (MatrixKind::Ku, 36, 11, t2),
                (MatrixKind::Ku, 61, 20, t2),
                (MatrixKind::Ku, 65, 21, t2),
                (MatrixKind::Ku, 69, 22, t2),
                (MatrixKind::Ku, 73, 23, t2),
                (MatrixKind::Ku, 98, 32, t2),
                (MatrixKind::Ku, 102, 33, t2),
                (MatrixKind::Ku, 106, 34, t2),
                (MatrixKind::Ku, 110, 35, t2),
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
                (MatrixKind::C, 58, 58, t0),
                (MatrixKind::C, 58, 61, t2),
                (MatrixKind::C, 60, 61, t4),
                (MatrixKind::C, 61, 58, t1),
                (MatrixKind::C, 61, 60, t3),
                (MatrixKind::C, 61, 61, t6),
                (MatrixKind::C, 62, 62, t0),
                (MatrixKind::C, 62, 65, t2),
                (MatrixKind::C, 64, 65, t4),
                (MatrixKind::C, 65, 62, t1),
                (MatrixKind::C, 65, 64, t3),
                (MatrixKind::C, 65, 65, t6),
                (MatrixKind::C, 66, 66, t0),
                (MatrixKind::C, 66, 69, t2),
                (MatrixKind::C, 68, 69, t4),
                (MatrixKind::C, 69, 66, t1),
                (MatrixKind::C, 69, 68, t3),
                (MatrixKind::C, 69, 69, t6),
                (MatrixKind::C, 70, 70, t0),
                (MatrixKind::C, 70, 73, t2),
                (MatrixKind::C, 72, 73, t4),
                (MatrixKind::C, 73, 70, t1),
                (MatrixKind::C, 73, 72, t3),
                (MatrixKind::C, 73, 73, t6),
                (MatrixKind::C, 95, 95, t0),
                (MatrixKind::C, 95, 98, t2),
                (MatrixKind::C, 97, 98, t4),
                (MatrixKind::C, 98, 95, t1),
                (MatrixKind::C, 98, 97, t3),
                (MatrixKind::C, 98, 98, t6),
                (MatrixKind::C, 99, 99, t0),
                (MatrixKind::C, 99, 102, t2),
                (MatrixKind::C, 101, 102, t4),
                (MatrixKind::C, 102, 99, t1),
                (MatrixKind::C, 102, 101, t3),
                (MatrixKind::C, 102, 102, t6),
                (MatrixKind::C, 103, 103, t0),
                (MatrixKind::C, 103, 106, t2),
                (MatrixKind::C, 105, 106, t4),
                (MatrixKind::C, 106, 103, t1),
                (MatrixKind::C, 106, 105, t3),
                (MatrixKind::C, 106, 106, t6),
                (MatrixKind::C, 107, 107, t0),
                (MatrixKind::C, 107, 110, t2),
                (MatrixKind::C, 109, 110, t4),
                (MatrixKind::C, 110, 107, t1),
                (MatrixKind::C, 110, 109, t3),
                (MatrixKind::C, 110, 110, t6),
                (MatrixKind::Cu, 21, 8, t0),
                (MatrixKind::Cu, 24, 8, t1),
                (MatrixKind::Cu, 25, 9, t0),
                (MatrixKind::Cu, 28, 9, t1),
                (MatrixKind::Cu, 29, 10, t0),
                (MatrixKind::Cu, 32, 10, t1),
                (MatrixKind::Cu, 33, 11, t0),
                (MatrixKind::Cu, 36, 11, t1),
                (MatrixKind::Cu, 58, 20, t0),
                (MatrixKind::Cu, 61, 20, t1),
                (MatrixKind::Cu, 62, 21, t0),
                (MatrixKind::Cu, 65, 21, t1),
                (MatrixKind::Cu, 66, 22, t0),
                (MatrixKind::Cu, 69, 22, t1),
                (MatrixKind::Cu, 70, 23, t0),
                (MatrixKind::Cu, 73, 23, t1),
                (MatrixKind::Cu, 95, 32, t0),
                (MatrixKind::Cu, 98, 32, t1),
                (MatrixKind::Cu, 99, 33, t0),
                (MatrixKind::Cu, 102, 33, t1),
                (MatrixKind::Cu, 103, 34, t0),
                (MatrixKind::Cu, 106, 34, t1),
                (MatrixKind::Cu, 107, 35, t0),
                (MatrixKind::Cu, 110, 35, t1),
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
                (MatrixKind::C, 60, 61, t0),
                (MatrixKind::C, 61, 60, t1),
                (MatrixKind::C, 64, 65, t0),
                (MatrixKind::C, 65, 64, t1),
                (MatrixKind::C, 68, 69, t0),
                (MatrixKind::C, 69, 68, t1),
                (MatrixKind::C, 72, 73, t0),
                (MatrixKind::C, 73, 72, t1),
                (MatrixKind::C, 97, 98, t0),
                (MatrixKind::C, 98, 97, t1),
                (MatrixKind::C, 101, 102, t0),
                (MatrixKind::C, 102, 101, t1),
                (MatrixKind::C, 105, 106, t0),
                (MatrixKind::C, 106, 105, t1),
                (MatrixKind::C, 109, 110, t0),
                (MatrixKind::C, 110, 109, t1),
                (MatrixKind::K, 24, 21, t2),
                (MatrixKind::K, 28, 25, t2),
                (MatrixKind::K, 32, 29, t2),
                (MatrixKind::K, 36, 33, t2),
                (MatrixKind::K, 61, 58, t2),
                (MatrixKind::K, 65, 62, t2),
                (MatrixKind::K, 69, 66, t2),
                (MatrixKind::K, 73, 70, t2),
                (MatrixKind::K, 98, 95, t2),
                (MatrixKind::K, 102, 99, t2),
                (MatrixKind::K, 106, 103, t2),
                (MatrixKind::K, 110, 107, t2),
                (MatrixKind::Ku, 24, 8, t2),
                (MatrixKind::Ku, 28, 9, t2),
                (MatrixKind::Ku, 32, 10, t2),
                (MatrixKind::Ku, 36, 11, t2),
                (MatrixKind::Ku, 61, 20, t2),
                (MatrixKind::Ku, 65, 21, t2),
                (MatrixKind::Ku, 69, 22, t2),
                (MatrixKind::Ku, 73, 23, t2),
                (MatrixKind::Ku, 98, 32, t2),
                (MatrixKind::Ku, 102, 33, t2),
                (MatrixKind::Ku, 106, 34, t2),
                (MatrixKind::Ku, 110, 35, t2),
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
                (MatrixKind::K, 58, 58, t4),
                (MatrixKind::K, 61, 61, t5),
                (MatrixKind::K, 62, 62, t4),
                (MatrixKind::K, 65, 65, t5),
                (MatrixKind::K, 66, 66, t4),
                (MatrixKind::K, 69, 69, t5),
                (MatrixKind::K, 70, 70, t4),
                (MatrixKind::K, 73, 73, t5),
                (MatrixKind::K, 95, 95, t4),
                (MatrixKind::K, 98, 98, t5),
                (MatrixKind::K, 99, 99, t4),
                (MatrixKind::K, 102, 102, t5),
                (MatrixKind::K, 103, 103, t4),
                (MatrixKind::K, 106, 106, t5),
                (MatrixKind::K, 107, 107, t4),
                (MatrixKind::K, 110, 110, t5),
                (MatrixKind::Ku, 21, 8, t4),
                (MatrixKind::Ku, 25, 9, t4),
                (MatrixKind::Ku, 29, 10, t4),
                (MatrixKind::Ku, 33, 11, t4),
                (MatrixKind::Ku, 58, 20, t4),
                (MatrixKind::Ku, 62, 21, t4),
                (MatrixKind::Ku, 66, 22, t4),
                (MatrixKind::Ku, 70, 23, t4),
                (MatrixKind::Ku, 95, 32, t4),
                (MatrixKind::Ku, 99, 33, t4),
                (MatrixKind::Ku, 103, 34, t4),
                (MatrixKind::Ku, 107, 35, t4),
            ],
        );
    }
}
pub use part_d_g::d_g;
#[allow(non_snake_case)]
mod part_d_k_cpl_z {
    use super::*;
    /// The entries of ∂/∂k_cpl_z that depend on the parameters, at `p`.
    pub fn d_k_cpl_z(p: &[f64], d: &mut Derivatives) {
        let t0 = f64::powi(p[48], 2);
        let t1 = -p[48];
        d.set(
            &[
                (MatrixKind::K, 1, 3, p[48]),
                (MatrixKind::K, 1, 40, p[48]),
                (MatrixKind::K, 3, 1, p[48]),
                (MatrixKind::K, 3, 3, t0),
                (MatrixKind::K, 3, 38, t1),
                (MatrixKind::K, 3, 40, t0),
                (MatrixKind::K, 38, 3, t1),
                (MatrixKind::K, 38, 77, p[48]),
                (MatrixKind::K, 40, 1, p[48]),
                (MatrixKind::K, 40, 3, t0),
                (MatrixKind::K, 40, 40, 2.0 * t0),
                (MatrixKind::K, 40, 75, t1),
                (MatrixKind::K, 40, 77, t0),
                (MatrixKind::K, 75, 40, t1),
                (MatrixKind::K, 75, 77, t1),
                (MatrixKind::K, 77, 38, p[48]),
                (MatrixKind::K, 77, 40, t0),
                (MatrixKind::K, 77, 75, t1),
                (MatrixKind::K, 77, 77, t0),
            ],
        );
    }
}
pub use part_d_k_cpl_z::d_k_cpl_z;
#[allow(non_snake_case)]
mod part_d_k_cpl_y {
    use super::*;
    /// The entries of ∂/∂k_cpl_y that depend on the parameters, at `p`.
    pub fn d_k_cpl_y(p: &[f64], d: &mut Derivatives) {
        let t0 = -p[48];
        let t1 = f64::powi(p[48], 2);
        d.set(
            &[
                (MatrixKind::K, 0, 4, t0),
                (MatrixKind::K, 0, 41, t0),
                (MatrixKind::K, 4, 0, t0),
                (MatrixKind::K, 4, 4, t1),
                (MatrixKind::K, 4, 37, p[48]),
                (MatrixKind::K, 4, 41, t1),
                (MatrixKind::K, 37, 4, p[48]),
                (MatrixKind::K, 37, 78, t0),
                (MatrixKind::K, 41, 0, t0),
                (MatrixKind::K, 41, 4, t1),
                (MatrixKind::K, 41, 41, 2.0 * t1),
                (MatrixKind::K, 41, 74, p[48]),
                (MatrixKind::K, 41, 78, t1),
                (MatrixKind::K, 74, 41, p[48]),
                (MatrixKind::K, 74, 78, p[48]),
                (MatrixKind::K, 78, 37, t0),
                (MatrixKind::K, 78, 41, t1),
                (MatrixKind::K, 78, 74, p[48]),
                (MatrixKind::K, 78, 78, t1),
            ],
        );
    }
}
pub use part_d_k_cpl_y::d_k_cpl_y;
#[allow(non_snake_case)]
mod part_d_c_cpl_z {
    use super::*;
    /// The entries of ∂/∂c_cpl_z that depend on the parameters, at `p`.
    pub fn d_c_cpl_z(p: &[f64], d: &mut Derivatives) {
        let t0 = f64::powi(p[48], 2);
        let t1 = -p[48];
        d.set(
            &[
                (MatrixKind::C, 1, 3, p[48]),
                (MatrixKind::C, 1, 40, p[48]),
                (MatrixKind::C, 3, 1, p[48]),
                (MatrixKind::C, 3, 3, t0),
                (MatrixKind::C, 3, 38, t1),
                (MatrixKind::C, 3, 40, t0),
                (MatrixKind::C, 38, 3, t1),
                (MatrixKind::C, 38, 77, p[48]),
                (MatrixKind::C, 40, 1, p[48]),
                (MatrixKind::C, 40, 3, t0),
                (MatrixKind::C, 40, 40, 2.0 * t0),
                (MatrixKind::C, 40, 75, t1),
                (MatrixKind::C, 40, 77, t0),
                (MatrixKind::C, 75, 40, t1),
                (MatrixKind::C, 75, 77, t1),
                (MatrixKind::C, 77, 38, p[48]),
                (MatrixKind::C, 77, 40, t0),
                (MatrixKind::C, 77, 75, t1),
                (MatrixKind::C, 77, 77, t0),
            ],
        );
    }
}
pub use part_d_c_cpl_z::d_c_cpl_z;
#[allow(non_snake_case)]
mod part_d_c_cpl_y {
    use super::*;
    /// The entries of ∂/∂c_cpl_y that depend on the parameters, at `p`.
    pub fn d_c_cpl_y(p: &[f64], d: &mut Derivatives) {
        let t0 = -p[48];
        let t1 = f64::powi(p[48], 2);
        d.set(
            &[
                (MatrixKind::C, 0, 4, t0),
                (MatrixKind::C, 0, 41, t0),
                (MatrixKind::C, 4, 0, t0),
                (MatrixKind::C, 4, 4, t1),
                (MatrixKind::C, 4, 37, p[48]),
                (MatrixKind::C, 4, 41, t1),
                (MatrixKind::C, 37, 4, p[48]),
                (MatrixKind::C, 37, 78, t0),
                (MatrixKind::C, 41, 0, t0),
                (MatrixKind::C, 41, 4, t1),
                (MatrixKind::C, 41, 41, 2.0 * t1),
                (MatrixKind::C, 41, 74, p[48]),
                (MatrixKind::C, 41, 78, t1),
                (MatrixKind::C, 74, 41, p[48]),
                (MatrixKind::C, 74, 78, p[48]),
                (MatrixKind::C, 78, 37, t0),
                (MatrixKind::C, 78, 41, t1),
                (MatrixKind::C, 78, 74, p[48]),
                (MatrixKind::C, 78, 78, t1),
            ],
        );
    }
}
pub use part_d_c_cpl_y::d_c_cpl_y;
#[allow(non_snake_case)]
mod part_d_l_end {
    use super::*;
    /// The entries of ∂/∂l_end that depend on the parameters, at `p`.
    pub fn d_l_end(p: &[f64], d: &mut Derivatives) {
        let t0 = -p[47];
        let t1 = 2.0 * p[46] * p[48];
        let t2 = -p[46];
        let t3 = 2.0 * p[47] * p[48];
        let t4 = -p[45];
        let t5 = 2.0 * p[44] * p[48];
        let t6 = -p[44];
        let t7 = 2.0 * p[45] * p[48];
        d.set(
            &[
                (MatrixKind::C, 0, 4, t0),
                (MatrixKind::C, 0, 41, t0),
                (MatrixKind::C, 1, 3, p[46]),
                (MatrixKind::C, 1, 40, p[46]),
                (MatrixKind::C, 3, 1, p[46]),
                (MatrixKind::C, 3, 3, t1),
                (MatrixKind::C, 3, 38, t2),
                (MatrixKind::C, 3, 40, t1),
                (MatrixKind::C, 4, 0, t0),
                (MatrixKind::C, 4, 4, t3),
                (MatrixKind::C, 4, 37, p[47]),
                (MatrixKind::C, 4, 41, t3),
                (MatrixKind::C, 37, 4, p[47]),
                (MatrixKind::C, 37, 78, t0),
                (MatrixKind::C, 38, 3, t2),
                (MatrixKind::C, 38, 77, p[46]),
                (MatrixKind::C, 40, 1, p[46]),
                (MatrixKind::C, 40, 3, t1),
                (MatrixKind::C, 40, 40, 4.0 * p[46] * p[48]),
                (MatrixKind::C, 40, 75, t2),
                (MatrixKind::C, 40, 77, t1),
                (MatrixKind::C, 41, 0, t0),
                (MatrixKind::C, 41, 4, t3),
                (MatrixKind::C, 41, 41, 4.0 * p[47] * p[48]),
                (MatrixKind::C, 41, 74, p[47]),
                (MatrixKind::C, 41, 78, t3),
                (MatrixKind::C, 74, 41, p[47]),
                (MatrixKind::C, 74, 78, p[47]),
                (MatrixKind::C, 75, 40, t2),
                (MatrixKind::C, 75, 77, t2),
                (MatrixKind::C, 77, 38, p[46]),
                (MatrixKind::C, 77, 40, t1),
                (MatrixKind::C, 77, 75, t2),
                (MatrixKind::C, 77, 77, t1),
                (MatrixKind::C, 78, 37, t0),
                (MatrixKind::C, 78, 41, t3),
                (MatrixKind::C, 78, 74, p[47]),
                (MatrixKind::C, 78, 78, t3),
                (MatrixKind::K, 0, 4, t4),
                (MatrixKind::K, 0, 41, t4),
                (MatrixKind::K, 1, 3, p[44]),
                (MatrixKind::K, 1, 40, p[44]),
                (MatrixKind::K, 3, 1, p[44]),
                (MatrixKind::K, 3, 3, t5),
                (MatrixKind::K, 3, 38, t6),
                (MatrixKind::K, 3, 40, t5),
                (MatrixKind::K, 4, 0, t4),
                (MatrixKind::K, 4, 4, t7),
                (MatrixKind::K, 4, 37, p[45]),
                (MatrixKind::K, 4, 41, t7),
                (MatrixKind::K, 37, 4, p[45]),
                (MatrixKind::K, 37, 78, t4),
                (MatrixKind::K, 38, 3, t6),
                (MatrixKind::K, 38, 77, p[44]),
                (MatrixKind::K, 40, 1, p[44]),
                (MatrixKind::K, 40, 3, t5),
                (MatrixKind::K, 40, 40, 4.0 * p[44] * p[48]),
                (MatrixKind::K, 40, 75, t6),
                (MatrixKind::K, 40, 77, t5),
                (MatrixKind::K, 41, 0, t4),
                (MatrixKind::K, 41, 4, t7),
                (MatrixKind::K, 41, 41, 4.0 * p[45] * p[48]),
                (MatrixKind::K, 41, 74, p[45]),
                (MatrixKind::K, 41, 78, t7),
                (MatrixKind::K, 74, 41, p[45]),
                (MatrixKind::K, 74, 78, p[45]),
                (MatrixKind::K, 75, 40, t6),
                (MatrixKind::K, 75, 77, t6),
                (MatrixKind::K, 77, 38, p[44]),
                (MatrixKind::K, 77, 40, t5),
                (MatrixKind::K, 77, 75, t6),
                (MatrixKind::K, 77, 77, t5),
                (MatrixKind::K, 78, 37, t4),
                (MatrixKind::K, 78, 41, t7),
                (MatrixKind::K, 78, 74, p[45]),
                (MatrixKind::K, 78, 78, t7),
            ],
        );
    }
}
pub use part_d_l_end::d_l_end;
#[allow(non_snake_case)]
mod part_d_k_pad {
    use super::*;
    /// The entries of ∂/∂k_pad that depend on the parameters, at `p`.
    pub fn d_k_pad(p: &[f64], d: &mut Derivatives) {
        let t0 = 2.0 / p[49] / p[50];
        let t1 = 2.0 / p[49] / p[51];
        let t2 = 2.0 / p[50] / p[51];
        let t3 = 1.0 / f64::powi(p[49], 2);
        let t4 = 1.0 / f64::powi(p[50], 2);
        let t5 = 1.0 / f64::powi(p[51], 2);
        let t6 = t0 + t1 + t2 + t3 + t4 + t5;
        let t7 = 2.0 / f64::powi(p[49], 2) / t6;
        let t8 = f64::powi(p[35], 2);
        let t9 = 2.0 * t8 / f64::powi(p[49], 2) / t6;
        let t10 = 1.0 / f64::powi(p[49], 2) / t6;
        let t11 = p[35] / f64::powi(p[49], 2) / t6;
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
                (MatrixKind::K, 59, 59, t7),
                (MatrixKind::K, 60, 60, t9),
                (MatrixKind::K, 63, 63, t7),
                (MatrixKind::K, 64, 64, t9),
                (MatrixKind::K, 67, 67, t7),
                (MatrixKind::K, 68, 68, t9),
                (MatrixKind::K, 71, 71, t7),
                (MatrixKind::K, 72, 72, t9),
                (MatrixKind::K, 96, 96, t7),
                (MatrixKind::K, 97, 97, t9),
                (MatrixKind::K, 100, 100, t7),
                (MatrixKind::K, 101, 101, t9),
                (MatrixKind::K, 104, 104, t7),
                (MatrixKind::K, 105, 105, t9),
                (MatrixKind::K, 108, 108, t7),
                (MatrixKind::K, 109, 109, t9),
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
                (MatrixKind::Ku, 59, 12, t10),
                (MatrixKind::Ku, 59, 13, t10),
                (MatrixKind::Ku, 60, 12, t11),
                (MatrixKind::Ku, 60, 13, t12),
                (MatrixKind::Ku, 63, 14, t10),
                (MatrixKind::Ku, 63, 15, t10),
                (MatrixKind::Ku, 64, 14, t11),
                (MatrixKind::Ku, 64, 15, t12),
                (MatrixKind::Ku, 67, 16, t10),
                (MatrixKind::Ku, 67, 17, t10),
                (MatrixKind::Ku, 68, 16, t11),
                (MatrixKind::Ku, 68, 17, t12),
                (MatrixKind::Ku, 71, 18, t10),
                (MatrixKind::Ku, 71, 19, t10),
                (MatrixKind::Ku, 72, 18, t11),
                (MatrixKind::Ku, 72, 19, t12),
                (MatrixKind::Ku, 96, 24, t10),
                (MatrixKind::Ku, 96, 25, t10),
                (MatrixKind::Ku, 97, 24, t11),
                (MatrixKind::Ku, 97, 25, t12),
                (MatrixKind::Ku, 100, 26, t10),
                (MatrixKind::Ku, 100, 27, t10),
                (MatrixKind::Ku, 101, 26, t11),
                (MatrixKind::Ku, 101, 27, t12),
                (MatrixKind::Ku, 104, 28, t10),
                (MatrixKind::Ku, 104, 29, t10),
                (MatrixKind::Ku, 105, 28, t11),
                (MatrixKind::Ku, 105, 29, t12),
                (MatrixKind::Ku, 108, 30, t10),
                (MatrixKind::Ku, 108, 31, t10),
                (MatrixKind::Ku, 109, 30, t11),
                (MatrixKind::Ku, 109, 31, t12),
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
        let t0 = 2.0 / p[49] / p[50];
        let t1 = 2.0 / p[49] / p[51];
        let t2 = 2.0 / p[50] / p[51];
        let t3 = 1.0 / f64::powi(p[49], 2);
        let t4 = 1.0 / f64::powi(p[50], 2);
        let t5 = 1.0 / f64::powi(p[51], 2);
        let t6 = t0 + t1 + t2 + t3 + t4 + t5;
        let t7 = 2.0 / f64::powi(p[50], 2) / t6;
        let t8 = f64::powi(p[35], 2);
        let t9 = 2.0 * t8 / f64::powi(p[50], 2) / t6;
        let t10 = 1.0 / f64::powi(p[50], 2) / t6;
        let t11 = p[35] / f64::powi(p[50], 2) / t6;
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
                (MatrixKind::K, 59, 59, t7),
                (MatrixKind::K, 60, 60, t9),
                (MatrixKind::K, 63, 63, t7),
                (MatrixKind::K, 64, 64, t9),
                (MatrixKind::K, 67, 67, t7),
                (MatrixKind::K, 68, 68, t9),
                (MatrixKind::K, 71, 71, t7),
                (MatrixKind::K, 72, 72, t9),
                (MatrixKind::K, 96, 96, t7),
                (MatrixKind::K, 97, 97, t9),
                (MatrixKind::K, 100, 100, t7),
                (MatrixKind::K, 101, 101, t9),
                (MatrixKind::K, 104, 104, t7),
                (MatrixKind::K, 105, 105, t9),
                (MatrixKind::K, 108, 108, t7),
                (MatrixKind::K, 109, 109, t9),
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
                (MatrixKind::Ku, 59, 12, t10),
                (MatrixKind::Ku, 59, 13, t10),
                (MatrixKind::Ku, 60, 12, t11),
                (MatrixKind::Ku, 60, 13, t12),
                (MatrixKind::Ku, 63, 14, t10),
                (MatrixKind::Ku, 63, 15, t10),
                (MatrixKind::Ku, 64, 14, t11),
                (MatrixKind::Ku, 64, 15, t12),
                (MatrixKind::Ku, 67, 16, t10),
                (MatrixKind::Ku, 67, 17, t10),
                (MatrixKind::Ku, 68, 16, t11),
                (MatrixKind::Ku, 68, 17, t12),
                (MatrixKind::Ku, 71, 18, t10),
                (MatrixKind::Ku, 71, 19, t10),
                (MatrixKind::Ku, 72, 18, t11),
                (MatrixKind::Ku, 72, 19, t12),
                (MatrixKind::Ku, 96, 24, t10),
                (MatrixKind::Ku, 96, 25, t10),
                (MatrixKind::Ku, 97, 24, t11),
                (MatrixKind::Ku, 97, 25, t12),
                (MatrixKind::Ku, 100, 26, t10),
                (MatrixKind::Ku, 100, 27, t10),
                (MatrixKind::Ku, 101, 26, t11),
                (MatrixKind::Ku, 101, 27, t12),
                (MatrixKind::Ku, 104, 28, t10),
                (MatrixKind::Ku, 104, 29, t10),
                (MatrixKind::Ku, 105, 28, t11),
                (MatrixKind::Ku, 105, 29, t12),
                (MatrixKind::Ku, 108, 30, t10),
                (MatrixKind::Ku, 108, 31, t10),
                (MatrixKind::Ku, 109, 30, t11),
                (MatrixKind::Ku, 109, 31, t12),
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
        let t0 = 2.0 / p[49] / p[50];
        let t1 = 2.0 / p[49] / p[51];
        let t2 = 2.0 / p[50] / p[51];
        let t3 = 1.0 / f64::powi(p[49], 2);
        let t4 = 1.0 / f64::powi(p[50], 2);
        let t5 = 1.0 / f64::powi(p[51], 2);
        let t6 = t0 + t1 + t2 + t3 + t4 + t5;
        let t7 = 2.0 / f64::powi(p[51], 2) / t6;
        let t8 = f64::powi(p[35], 2);
        let t9 = 2.0 * t8 / f64::powi(p[51], 2) / t6;
        let t10 = 1.0 / f64::powi(p[51], 2) / t6;
        let t11 = p[35] / f64::powi(p[51], 2) / t6;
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
                (MatrixKind::K, 59, 59, t7),
                (MatrixKind::K, 60, 60, t9),
                (MatrixKind::K, 63, 63, t7),
                (MatrixKind::K, 64, 64, t9),
                (MatrixKind::K, 67, 67, t7),
                (MatrixKind::K, 68, 68, t9),
                (MatrixKind::K, 71, 71, t7),
                (MatrixKind::K, 72, 72, t9),
                (MatrixKind::K, 96, 96, t7),
                (MatrixKind::K, 97, 97, t9),
                (MatrixKind::K, 100, 100, t7),
                (MatrixKind::K, 101, 101, t9),
                (MatrixKind::K, 104, 104, t7),
                (MatrixKind::K, 105, 105, t9),
                (MatrixKind::K, 108, 108, t7),
                (MatrixKind::K, 109, 109, t9),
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
                (MatrixKind::Ku, 59, 12, t10),
                (MatrixKind::Ku, 59, 13, t10),
                (MatrixKind::Ku, 60, 12, t11),
                (MatrixKind::Ku, 60, 13, t12),
                (MatrixKind::Ku, 63, 14, t10),
                (MatrixKind::Ku, 63, 15, t10),
                (MatrixKind::Ku, 64, 14, t11),
                (MatrixKind::Ku, 64, 15, t12),
                (MatrixKind::Ku, 67, 16, t10),
                (MatrixKind::Ku, 67, 17, t10),
                (MatrixKind::Ku, 68, 16, t11),
                (MatrixKind::Ku, 68, 17, t12),
                (MatrixKind::Ku, 71, 18, t10),
                (MatrixKind::Ku, 71, 19, t10),
                (MatrixKind::Ku, 72, 18, t11),
                (MatrixKind::Ku, 72, 19, t12),
                (MatrixKind::Ku, 96, 24, t10),
                (MatrixKind::Ku, 96, 25, t10),
                (MatrixKind::Ku, 97, 24, t11),
                (MatrixKind::Ku, 97, 25, t12),
                (MatrixKind::Ku, 100, 26, t10),
                (MatrixKind::Ku, 100, 27, t10),
                (MatrixKind::Ku, 101, 26, t11),
                (MatrixKind::Ku, 101, 27, t12),
                (MatrixKind::Ku, 104, 28, t10),
                (MatrixKind::Ku, 104, 29, t10),
                (MatrixKind::Ku, 105, 28, t11),
                (MatrixKind::Ku, 105, 29, t12),
                (MatrixKind::Ku, 108, 30, t10),
                (MatrixKind::Ku, 108, 31, t10),
                (MatrixKind::Ku, 109, 30, t11),
                (MatrixKind::Ku, 109, 31, t12),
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
        let t0 = 2.0 / p[52] / p[53];
        let t1 = 2.0 / p[52] / p[54];
        let t2 = 2.0 / p[53] / p[54];
        let t3 = 1.0 / f64::powi(p[52], 2);
        let t4 = 1.0 / f64::powi(p[53], 2);
        let t5 = 1.0 / f64::powi(p[54], 2);
        let t6 = t0 + t1 + t2 + t3 + t4 + t5;
        let t7 = 2.0 / f64::powi(p[52], 2) / t6;
        let t8 = f64::powi(p[35], 2);
        let t9 = 2.0 * t8 / f64::powi(p[52], 2) / t6;
        let t10 = 1.0 / f64::powi(p[52], 2) / t6;
        let t11 = p[35] / f64::powi(p[52], 2) / t6;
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
                (MatrixKind::C, 59, 59, t7),
                (MatrixKind::C, 60, 60, t9),
                (MatrixKind::C, 63, 63, t7),
                (MatrixKind::C, 64, 64, t9),
                (MatrixKind::C, 67, 67, t7),
                (MatrixKind::C, 68, 68, t9),
                (MatrixKind::C, 71, 71, t7),
                (MatrixKind::C, 72, 72, t9),
                (MatrixKind::C, 96, 96, t7),
                (MatrixKind::C, 97, 97, t9),
                (MatrixKind::C, 100, 100, t7),
                (MatrixKind::C, 101, 101, t9),
                (MatrixKind::C, 104, 104, t7),
                (MatrixKind::C, 105, 105, t9),
                (MatrixKind::C, 108, 108, t7),
                (MatrixKind::C, 109, 109, t9),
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
                (MatrixKind::Cu, 59, 12, t10),
                (MatrixKind::Cu, 59, 13, t10),
                (MatrixKind::Cu, 60, 12, t11),
                (MatrixKind::Cu, 60, 13, t12),
                (MatrixKind::Cu, 63, 14, t10),
                (MatrixKind::Cu, 63, 15, t10),
                (MatrixKind::Cu, 64, 14, t11),
                (MatrixKind::Cu, 64, 15, t12),
                (MatrixKind::Cu, 67, 16, t10),
                (MatrixKind::Cu, 67, 17, t10),
                (MatrixKind::Cu, 68, 16, t11),
                (MatrixKind::Cu, 68, 17, t12),
                (MatrixKind::Cu, 71, 18, t10),
                (MatrixKind::Cu, 71, 19, t10),
                (MatrixKind::Cu, 72, 18, t11),
                (MatrixKind::Cu, 72, 19, t12),
                (MatrixKind::Cu, 96, 24, t10),
                (MatrixKind::Cu, 96, 25, t10),
                (MatrixKind::Cu, 97, 24, t11),
                (MatrixKind::Cu, 97, 25, t12),
                (MatrixKind::Cu, 100, 26, t10),
                (MatrixKind::Cu, 100, 27, t10),
                (MatrixKind::Cu, 101, 26, t11),
                (MatrixKind::Cu, 101, 27, t12),
                (MatrixKind::Cu, 104, 28, t10),
                (MatrixKind::Cu, 104, 29, t10),
                (MatrixKind::Cu, 105, 28, t11),
                (MatrixKind::Cu, 105, 29, t12),
                (MatrixKind::Cu, 108, 30, t10),
                (MatrixKind::Cu, 108, 31, t10),
                (MatrixKind::Cu, 109, 30, t11),
                (MatrixKind::Cu, 109, 31, t12),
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
        let t0 = 2.0 / p[52] / p[53];
        let t1 = 2.0 / p[52] / p[54];
        let t2 = 2.0 / p[53] / p[54];
        let t3 = 1.0 / f64::powi(p[52], 2);
        let t4 = 1.0 / f64::powi(p[53], 2);
        let t5 = 1.0 / f64::powi(p[54], 2);
        let t6 = t0 + t1 + t2 + t3 + t4 + t5;
        let t7 = 2.0 / f64::powi(p[53], 2) / t6;
        let t8 = f64::powi(p[35], 2);
        let t9 = 2.0 * t8 / f64::powi(p[53], 2) / t6;
        let t10 = 1.0 / f64::powi(p[53], 2) / t6;
        let t11 = p[35] / f64::powi(p[53], 2) / t6;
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
                (MatrixKind::C, 59, 59, t7),
                (MatrixKind::C, 60, 60, t9),
                (MatrixKind::C, 63, 63, t7),
                (MatrixKind::C, 64, 64, t9),
                (MatrixKind::C, 67, 67, t7),
                (MatrixKind::C, 68, 68, t9),
                (MatrixKind::C, 71, 71, t7),
                (MatrixKind::C, 72, 72, t9),
                (MatrixKind::C, 96, 96, t7),
                (MatrixKind::C, 97, 97, t9),
                (MatrixKind::C, 100, 100, t7),
                (MatrixKind::C, 101, 101, t9),
                (MatrixKind::C, 104, 104, t7),
                (MatrixKind::C, 105, 105, t9),
                (MatrixKind::C, 108, 108, t7),
                (MatrixKind::C, 109, 109, t9),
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
                (MatrixKind::Cu, 59, 12, t10),
                (MatrixKind::Cu, 59, 13, t10),
                (MatrixKind::Cu, 60, 12, t11),
                (MatrixKind::Cu, 60, 13, t12),
                (MatrixKind::Cu, 63, 14, t10),
                (MatrixKind::Cu, 63, 15, t10),
                (MatrixKind::Cu, 64, 14, t11),
                (MatrixKind::Cu, 64, 15, t12),
                (MatrixKind::Cu, 67, 16, t10),
                (MatrixKind::Cu, 67, 17, t10),
                (MatrixKind::Cu, 68, 16, t11),
                (MatrixKind::Cu, 68, 17, t12),
                (MatrixKind::Cu, 71, 18, t10),
                (MatrixKind::Cu, 71, 19, t10),
                (MatrixKind::Cu, 72, 18, t11),
                (MatrixKind::Cu, 72, 19, t12),
                (MatrixKind::Cu, 96, 24, t10),
                (MatrixKind::Cu, 96, 25, t10),
                (MatrixKind::Cu, 97, 24, t11),
                (MatrixKind::Cu, 97, 25, t12),
                (MatrixKind::Cu, 100, 26, t10),
                (MatrixKind::Cu, 100, 27, t10),
                (MatrixKind::Cu, 101, 26, t11),
                (MatrixKind::Cu, 101, 27, t12),
                (MatrixKind::Cu, 104, 28, t10),
                (MatrixKind::Cu, 104, 29, t10),
                (MatrixKind::Cu, 105, 28, t11),
                (MatrixKind::Cu, 105, 29, t12),
                (MatrixKind::Cu, 108, 30, t10),
                (MatrixKind::Cu, 108, 31, t10),
                (MatrixKind::Cu, 109, 30, t11),
                (MatrixKind::Cu, 109, 31, t12),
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
        let t0 = 2.0 / p[52] / p[53];
        let t1 = 2.0 / p[52] / p[54];
        let t2 = 2.0 / p[53] / p[54];
        let t3 = 1.0 / f64::powi(p[52], 2);
        let t4 = 1.0 / f64::powi(p[53], 2);
        let t5 = 1.0 / f64::powi(p[54], 2);
        let t6 = t0 + t1 + t2 + t3 + t4 + t5;
        let t7 = 2.0 / f64::powi(p[54], 2) / t6;
        let t8 = f64::powi(p[35], 2);
        let t9 = 2.0 * t8 / f64::powi(p[54], 2) / t6;
        let t10 = 1.0 / f64::powi(p[54], 2) / t6;
        let t11 = p[35] / f64::powi(p[54], 2) / t6;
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
                (MatrixKind::C, 59, 59, t7),
                (MatrixKind::C, 60, 60, t9),
                (MatrixKind::C, 63, 63, t7),
                (MatrixKind::C, 64, 64, t9),
                (MatrixKind::C, 67, 67, t7),
                (MatrixKind::C, 68, 68, t9),
                (MatrixKind::C, 71, 71, t7),
                (MatrixKind::C, 72, 72, t9),
                (MatrixKind::C, 96, 96, t7),
                (MatrixKind::C, 97, 97, t9),
                (MatrixKind::C, 100, 100, t7),
                (MatrixKind::C, 101, 101, t9),
                (MatrixKind::C, 104, 104, t7),
                (MatrixKind::C, 105, 105, t9),
                (MatrixKind::C, 108, 108, t7),
                (MatrixKind::C, 109, 109, t9),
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
                (MatrixKind::Cu, 59, 12, t10),
                (MatrixKind::Cu, 59, 13, t10),
                (MatrixKind::Cu, 60, 12, t11),
                (MatrixKind::Cu, 60, 13, t12),
                (MatrixKind::Cu, 63, 14, t10),
                (MatrixKind::Cu, 63, 15, t10),
                (MatrixKind::Cu, 64, 14, t11),
                (MatrixKind::Cu, 64, 15, t12),
                (MatrixKind::Cu, 67, 16, t10),
                (MatrixKind::Cu, 67, 17, t10),
                (MatrixKind::Cu, 68, 16, t11),
                (MatrixKind::Cu, 68, 17, t12),
                (MatrixKind::Cu, 71, 18, t10),
                (MatrixKind::Cu, 71, 19, t10),
                (MatrixKind::Cu, 72, 18, t11),
                (MatrixKind::Cu, 72, 19, t12),
                (MatrixKind::Cu, 96, 24, t10),
                (MatrixKind::Cu, 96, 25, t10),
                (MatrixKind::Cu, 97, 24, t11),
                (MatrixKind::Cu, 97, 25, t12),
                (MatrixKind::Cu, 100, 26, t10),
                (MatrixKind::Cu, 100, 27, t10),
                (MatrixKind::Cu, 101, 26, t11),
                (MatrixKind::Cu, 101, 27, t12),
                (MatrixKind::Cu, 104, 28, t10),
                (MatrixKind::Cu, 104, 29, t10),
                (MatrixKind::Cu, 105, 28, t11),
                (MatrixKind::Cu, 105, 29, t12),
                (MatrixKind::Cu, 108, 30, t10),
                (MatrixKind::Cu, 108, 31, t10),
                (MatrixKind::Cu, 109, 30, t11),
                (MatrixKind::Cu, 109, 31, t12),
            ],
        );
    }
}
pub use part_d_c_subgrade::d_c_subgrade;
mod part_matrices {
    use super::*;
    /// Sets the non-zero entries of M, C, K (111 × 111), Ku, Cu (111 × 36), the static load, Co (18 × 111) and the input positions in zeroed `out`, at the parameter values `p` (SI, in the order of `Params`).
    pub fn matrices(p: &[f64], out: &mut Matrices) {
        let t0 = p[0] * p[43];
        let t1 = p[1] * p[43];
        let t2 = p[2] * p[43];
        let t3 = p[3] * p[43];
        let t4 = -p[32];
        let t5 = 4.0 * p[17];
        let t6 = p[47] + t5;
        let t7 = 4.0 * p[17] * p[29];
        let t8 = p[47] * p[48];
        let t9 = -t8;
        let t10 = 2.0 * p[17];
        let t11 = -t10;
        let t12 = -p[47];
        let t13 = 4.0 * p[16];
        let t14 = p[46] + t13;
        let t15 = p[46] * p[48];
        let t16 = 2.0 * p[16];
        let t17 = -t16;
        let t18 = -p[46];
        let t19 = f64::powi(p[26], 2);
        let t20 = 4.0 * p[16] * t19;
        let t21 = f64::powi(p[29], 2);
        let t22 = 4.0 * p[17] * t21;
        let t23 = t20 + t22;
        let t24 = -(2.0 * p[17] * p[29]);
        let t25 = 2.0 * p[16] * t19;
        let t26 = -t25;
        let t27 = f64::powi(p[32], 2);
        let t28 = 4.0 * p[16] * t27;
        let t29 = f64::powi(p[48], 2);
        let t30 = p[46] * t29;
        let t31 = t28 + t30;
        let t32 = 2.0 * p[16] * p[32];
        let t33 = -t32;
        let t34 = -t15;
        let t35 = 4.0 * p[17] * t27;
        let t36 = p[47] * t29;
        let t37 = t35 + t36;
        let t38 = 2.0 * p[17] * p[32];
        let t39 = -t38;
        let t40 = 2.0 * p[21];
        let t41 = t10 + t40;
        let t42 = -t40;
        let t43 = 2.0 * p[21] * p[30];
        let t44 = 2.0 * p[20];
        let t45 = t16 + t44;
        let t46 = -t44;
        let t47 = f64::powi(p[27], 2);
        let t48 = 2.0 * p[20] * t47;
        let t49 = t25 + t48;
        let t50 = -t48;
        let t51 = 4.0 * p[25];
        let t52 = t40 + t51;
        let t53 = 4.0 * p[25] * p[31];
        let t54 = -t43 + t53;
        let t55 = 2.0 * p[25];
        let t56 = -t55;
        let t57 = 8.0 * p[24];
        let t58 = t44 + t57;
        let t59 = 4.0 * p[24];
        let t60 = -t59;
        let t61 = f64::powi(p[30], 2);
        let t62 = 2.0 * p[21] * t61;
        let t63 = f64::powi(p[31], 2);
        let t64 = 4.0 * p[25] * t63;
        let t65 = f64::powi(p[28], 2);
        let t66 = 8.0 * p[24] * t65;
        let t67 = t48 + t62 + t64 + t66;
        let t68 = -(2.0 * p[25] * p[31]);
        let t69 = 4.0 * p[24] * t65;
        let t70 = -t69;
        let t71 = f64::powi(p[33], 2);
        let t72 = 8.0 * p[24] * t71;
        let t73 = f64::powi(p[34], 2);
        let t74 = 8.0 * p[24] * t73;
        let t75 = t72 + t74;
        let t76 = 4.0 * p[24] * p[33];
        let t77 = -t76;
        let t78 = 4.0 * p[25] * t71;
        let t79 = 2.0 * p[25] * p[33];
        let t80 = -t79;
        let t81 = 2.0 * p[37] / p[41];
        let t82 = t55 + t81;
        let t83 = 2.0 * p[38] / p[41];
        let t84 = 1.0 / f64::powi(p[52], 1);
        let t85 = 1.0 / f64::powi(p[53], 1);
        let t86 = 1.0 / f64::powi(p[54], 1);
        let t87 = t84 + t85 + t86;
        let t88 = 2.0 / t87;
        let t89 = t88 + t59;
        let t90 = f64::powi(p[35], 2);
        let t91 = 2.0 * t90 / t87;
        let t92 = t91 + t69;
        let t93 = p[12] * p[41] / p[42];
        let t94 = -t93;
        let t95 = -t83;
        let t96 = 2.0 * p[39] / p[41];
        let t97 = 2.0 * p[40] * t90 / p[41];
        let t98 = t96 + t97;
        let t99 = 4.0 * p[15];
        let t100 = p[45] + t99;
        let t101 = 4.0 * p[15] * p[29];
        let t102 = p[45] * p[48];
        let t103 = -t102;
        let t104 = 2.0 * p[15];
        let t105 = -t104;
        let t106 = -p[45];
        let t107 = 4.0 * p[14];
        let t108 = p[44] + t107;
        let t109 = p[44] * p[48];
        let t110 = 2.0 * p[14];
        let t111 = -t110;
        let t112 = -p[44];
        let t113 = 4.0 * p[14] * t19;
        let t114 = 4.0 * p[15] * t21;
        let t115 = t113 + t114;
        let t116 = -(2.0 * p[15] * p[29]);
        let t117 = 2.0 * p[14] * t19;
        let t118 = -t117;
        let t119 = 4.0 * p[14] * t27;
        let t120 = p[44] * t29;
        let t121 = t119 + t120;
        let t122 = 2.0 * p[14] * p[32];
        let t123 = -t122;
        let t124 = -t109;
        let t125 = 4.0 * p[15] * t27;
        let t126 = 4.0 * p[19] * t47;
        let t127 = p[45] * t29;
        let t128 = t125 + t126 + t127;
        let t129 = 2.0 * p[15] * p[32];
        let t130 = -t129;
        let t131 = 2.0 * p[19] * t47;
        let t132 = -t131;
        let t133 = 2.0 * p[19];
        let t134 = t104 + t133;
        let t135 = -t133;
        let t136 = 2.0 * p[19] * p[30];
        let t137 = 4.0 * p[18];
        let t138 = t110 + t137;
        let t139 = -t137;
        let t140 = 4.0 * p[18] * t47;
        let t141 = t117 + t140;
        let t142 = -t140;
        let t143 = 4.0 * p[23];
        let t144 = t133 + t143;
        let t145 = 4.0 * p[23] * p[31];
        let t146 = -t136 + t145;
        let t147 = 2.0 * p[23];
        let t148 = -t147;
        let t149 = 8.0 * p[22];
        let t150 = t137 + t149;
        let t151 = 4.0 * p[22];
        let t152 = -t151;
        let t153 = 2.0 * p[19] * t61;
        let t154 = 4.0 * p[23] * t63;
        let t155 = 8.0 * p[22] * t65;
        let t156 = t153 + t140 + t154 + t155;
        let t157 = -(2.0 * p[23] * p[31]);
        let t158 = 4.0 * p[22] * t65;
        let t159 = -t158;
        let t160 = 8.0 * p[22] * t71;
        let t161 = 8.0 * p[22] * t73;
        let t162 = t160 + t161;
        let t163 = 4.0 * p[22] * p[33];
        let t164 = -t163;
        let t165 = 4.0 * p[23] * t65;
        let t166 = 4.0 * p[23] * t71;
        let t167 = t131 + t165 + t166;
        let t168 = 2.0 * p[23] * p[33];
        let t169 = -t168;
        let t170 = 2.0 * p[23] * t65;
        let t171 = -t170;
        let t172 = p[1] * p[36] * p[43] / 2.0 / p[35];
        let t173 = p[2] * p[36] * p[43] / 2.0 / p[35];
        let t174 = p[0] * p[36] * p[43] / 4.0 / p[35];
        let t175 = p[3] * p[36] * p[43] / p[35];
        let t176 = t172 + t173 + t174 + t147 + t175;
        let t177 = -(2.0 * p[37]);
        let t178 = 1.0 / f64::powi(p[49], 1);
        let t179 = 1.0 / f64::powi(p[50], 1);
        let t180 = 1.0 / f64::powi(p[51], 1);
        let t181 = t178 + t179 + t180;
        let t182 = 2.0 / t181;
        let t183 = t182 + t151;
        let t184 = 2.0 * t90 / t181;
        let t185 = t184 + t158;
        let t186 = 2.0 * p[35] * p[36] * p[40] / p[42];
        let t187 = 2.0 * p[38];
        let t188 = -p[3] * p[35] * p[36] * p[43] - p[1] * p[35] * p[36] * p[43] / 2.0
            - p[2] * p[35] * p[36] * p[43] / 2.0 - p[0] * p[35] * p[36] * p[43] / 4.0
            + t170 + t187;
        let t189 = t172 + t173 + t174 + t175;
        let t190 = 1.0 / f64::powi(t181, 1);
        let t191 = p[35] / t181;
        let t192 = -t191;
        let t193 = 1.0 / f64::powi(t87, 1);
        let t194 = p[35] / t87;
        let t195 = -t194;
        let t196 = p[32] + p[33];
        let t197 = p[32] - p[33];
        let t198 = p[33] - p[32];
        let t199 = -p[32] - p[33];
        let t200 = p[32] + p[33] - 2.0 * p[48];
        let t201 = p[32] - 2.0 * p[48] - p[33];
        let t202 = p[33] - 2.0 * p[48] - p[32];
        let t203 = -2.0 * p[48] - p[32] - p[33];
        let t204 = p[32] + p[33] - 4.0 * p[48];
        let t205 = p[32] - 4.0 * p[48] - p[33];
        let t206 = p[33] - 4.0 * p[48] - p[32];
        let t207 = -4.0 * p[48] - p[32] - p[33];
        out.static_load[1] = t0;
        out.static_load[6] = t1;
        out.static_load[9] = t1;
        out.static_load[12] = t2;
        out.static_load[17] = t2;
        out.static_load[22] = t3;
        out.static_load[26] = t3;
        out.static_load[30] = t3;
        out.static_load[34] = t3;
        out.static_load[38] = t0;
        out.static_load[43] = t1;
        out.static_load[46] = t1;
        out.static_load[49] = t2;
        out.static_load[54] = t2;
        out.static_load[59] = t3;
        out.static_load[63] = t3;
        out.static_load[67] = t3;
        out.static_load[71] = t3;
        out.static_load[75] = t0;
        out.static_load[80] = t1;
        out.static_load[83] = t1;
        out.static_load[86] = t2;
        out.static_load[91] = t2;
        out.static_load[96] = t3;
        out.static_load[100] = t3;
        out.static_load[104] = t3;
        out.static_load[108] = t3;
        out.co[(0, 1)] = 1.0;
        out.co[(1, 0)] = 1.0;
        out.co[(2, 1)] = 1.0;
        out.co[(2, 3)] = t4;
        out.co[(3, 0)] = 1.0;
        out.co[(3, 4)] = p[32];
        out.co[(4, 1)] = 1.0;
        out.co[(4, 3)] = p[32];
        out.co[(5, 0)] = 1.0;
        out.co[(5, 4)] = t4;
        out.co[(6, 38)] = 1.0;
        out.co[(7, 37)] = 1.0;
        out.co[(8, 38)] = 1.0;
        out.co[(8, 40)] = t4;
        out.co[(9, 37)] = 1.0;
        out.co[(9, 41)] = p[32];
        out.co[(10, 38)] = 1.0;
        out.co[(10, 40)] = p[32];
        out.co[(11, 37)] = 1.0;
        out.co[(11, 41)] = t4;
        out.co[(12, 75)] = 1.0;
        out.co[(13, 74)] = 1.0;
        out.co[(14, 75)] = 1.0;
        out.co[(14, 77)] = t4;
        out.co[(15, 74)] = 1.0;
        out.co[(15, 78)] = p[32];
        out.co[(16, 75)] = 1.0;
        out.co[(16, 77)] = p[32];
        out.co[(17, 74)] = 1.0;
        out.co[(17, 78)] = t4;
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
        out.m[(37, 37)] = p[0];
        out.m[(38, 38)] = p[0];
        out.m[(39, 39)] = p[4];
        out.m[(40, 40)] = p[5];
        out.m[(41, 41)] = p[6];
        out.m[(42, 42)] = p[1];
        out.m[(43, 43)] = p[1];
        out.m[(44, 44)] = p[7];
        out.m[(45, 45)] = p[1];
        out.m[(46, 46)] = p[1];
        out.m[(47, 47)] = p[7];
        out.m[(48, 48)] = p[2];
        out.m[(49, 49)] = p[2];
        out.m[(50, 50)] = p[8];
        out.m[(51, 51)] = p[9];
        out.m[(52, 52)] = p[10];
        out.m[(53, 53)] = p[2];
        out.m[(54, 54)] = p[2];
        out.m[(55, 55)] = p[8];
        out.m[(56, 56)] = p[9];
        out.m[(57, 57)] = p[10];
        out.m[(58, 58)] = p[3];
        out.m[(59, 59)] = p[3];
        out.m[(60, 60)] = p[11];
        out.m[(61, 61)] = p[13];
        out.m[(62, 62)] = p[3];
        out.m[(63, 63)] = p[3];
        out.m[(64, 64)] = p[11];
        out.m[(65, 65)] = p[13];
        out.m[(66, 66)] = p[3];
        out.m[(67, 67)] = p[3];
        out.m[(68, 68)] = p[11];
        out.m[(69, 69)] = p[13];
        out.m[(70, 70)] = p[3];
        out.m[(71, 71)] = p[3];
        out.m[(72, 72)] = p[11];
        out.m[(73, 73)] = p[13];
        out.m[(74, 74)] = p[0];
        out.m[(75, 75)] = p[0];
        out.m[(76, 76)] = p[4];
        out.m[(77, 77)] = p[5];
        out.m[(78, 78)] = p[6];
        out.m[(79, 79)] = p[1];
        out.m[(80, 80)] = p[1];
        out.m[(81, 81)] = p[7];
        out.m[(82, 82)] = p[1];
        out.m[(83, 83)] = p[1];
        out.m[(84, 84)] = p[7];
        out.m[(85, 85)] = p[2];
        out.m[(86, 86)] = p[2];
        out.m[(87, 87)] = p[8];
        out.m[(88, 88)] = p[9];
        out.m[(89, 89)] = p[10];
        out.m[(90, 90)] = p[2];
        out.m[(91, 91)] = p[2];
        out.m[(92, 92)] = p[8];
        out.m[(93, 93)] = p[9];
        out.m[(94, 94)] = p[10];
        out.m[(95, 95)] = p[3];
        out.m[(96, 96)] = p[3];
        out.m[(97, 97)] = p[11];
        out.m[(98, 98)] = p[13];
        out.m[(99, 99)] = p[3];
        out.m[(100, 100)] = p[3];
        out.m[(101, 101)] = p[11];
        out.m[(102, 102)] = p[13];
        out.m[(103, 103)] = p[3];
        out.m[(104, 104)] = p[3];
        out.m[(105, 105)] = p[11];
        out.m[(106, 106)] = p[13];
        out.m[(107, 107)] = p[3];
        out.m[(108, 108)] = p[3];
        out.m[(109, 109)] = p[11];
        out.m[(110, 110)] = p[13];
        out.c[(0, 0)] = t6;
        out.c[(0, 2)] = t7;
        out.c[(0, 4)] = t9;
        out.c[(0, 5)] = t11;
        out.c[(0, 8)] = t11;
        out.c[(0, 37)] = t12;
        out.c[(0, 41)] = t9;
        out.c[(1, 1)] = t14;
        out.c[(1, 3)] = t15;
        out.c[(1, 6)] = t17;
        out.c[(1, 9)] = t17;
        out.c[(1, 38)] = t18;
        out.c[(1, 40)] = t15;
        out.c[(2, 0)] = t7;
        out.c[(2, 2)] = t23;
        out.c[(2, 5)] = t24;
        out.c[(2, 7)] = t26;
        out.c[(2, 8)] = t24;
        out.c[(2, 10)] = t26;
        out.c[(3, 1)] = t15;
        out.c[(3, 3)] = t31;
        out.c[(3, 6)] = t32;
        out.c[(3, 9)] = t33;
        out.c[(3, 38)] = t34;
        out.c[(3, 40)] = t30;
        out.c[(4, 0)] = t9;
        out.c[(4, 4)] = t37;
        out.c[(4, 5)] = t39;
        out.c[(4, 8)] = t38;
        out.c[(4, 37)] = t8;
        out.c[(4, 41)] = t36;
        out.c[(5, 0)] = t11;
        out.c[(5, 2)] = t24;
        out.c[(5, 4)] = t39;
        out.c[(5, 5)] = t41;
        out.c[(5, 11)] = t42;
        out.c[(5, 13)] = t43;
        out.c[(6, 1)] = t17;
        out.c[(6, 3)] = t32;
        out.c[(6, 6)] = t45;
        out.c[(6, 12)] = t46;
        out.c[(7, 2)] = t26;
        out.c[(7, 7)] = t49;
        out.c[(7, 13)] = t50;
        out.c[(8, 0)] = t11;
        out.c[(8, 2)] = t24;
        out.c[(8, 4)] = t38;
        out.c[(8, 8)] = t41;
        out.c[(8, 16)] = t42;
        out.c[(8, 18)] = t43;
        out.c[(9, 1)] = t17;
        out.c[(9, 3)] = t33;
        out.c[(9, 9)] = t45;
        out.c[(9, 17)] = t46;
        out.c[(10, 2)] = t26;
        out.c[(10, 10)] = t49;
        out.c[(10, 18)] = t50;
        out.c[(11, 5)] = t42;
        out.c[(11, 11)] = t52;
        out.c[(11, 13)] = t54;
        out.c[(11, 21)] = t56;
        out.c[(11, 25)] = t56;
        out.c[(12, 6)] = t46;
        out.c[(12, 12)] = t58;
        out.c[(12, 22)] = t60;
        out.c[(12, 26)] = t60;
        out.c[(13, 5)] = t43;
        out.c[(13, 7)] = t50;
        out.c[(13, 11)] = t54;
        out.c[(13, 13)] = t67;
        out.c[(13, 21)] = t68;
        out.c[(13, 23)] = t70;
        out.c[(13, 25)] = t68;
        out.c[(13, 27)] = t70;
        out.c[(14, 14)] = t75;
        out.c[(14, 22)] = t76;
        out.c[(14, 26)] = t77;
        out.c[(15, 15)] = t78;
        out.c[(15, 21)] = t80;
        out.c[(15, 25)] = t79;
        out.c[(16, 8)] = t42;
        out.c[(16, 16)] = t52;
        out.c[(16, 18)] = t54;
        out.c[(16, 29)] = t56;
        out.c[(16, 33)] = t56;
        out.c[(17, 9)] = t46;
        out.c[(17, 17)] = t58;
        out.c[(17, 30)] = t60;
        out.c[(17, 34)] = t60;
        out.c[(18, 8)] = t43;
        out.c[(18, 10)] = t50;
        out.c[(18, 16)] = t54;
        out.c[(18, 18)] = t67;
        out.c[(18, 29)] = t68;
        out.c[(18, 31)] = t70;
        out.c[(18, 33)] = t68;
        out.c[(18, 35)] = t70;
        out.c[(19, 19)] = t75;
        out.c[(19, 30)] = t76;
        out.c[(19, 34)] = t77;
        out.c[(20, 20)] = t78;
        out.c[(20, 29)] = t80;
        out.c[(20, 33)] = t79;
        out.c[(21, 11)] = t56;
        out.c[(21, 13)] = t68;
        out.c[(21, 15)] = t80;
        out.c[(21, 21)] = t82;
        out.c[(21, 24)] = t83;
        out.c[(22, 12)] = t60;
        out.c[(22, 14)] = t76;
        out.c[(22, 22)] = t89;
        out.c[(23, 13)] = t70;
        out.c[(23, 23)] = t92;
        out.c[(23, 24)] = t94;
        out.c[(24, 21)] = t95;
        out.c[(24, 23)] = t93;
        out.c[(24, 24)] = t98;
        out.c[(25, 11)] = t56;
        out.c[(25, 13)] = t68;
        out.c[(25, 15)] = t79;
        out.c[(25, 25)] = t82;
        out.c[(25, 28)] = t83;
        out.c[(26, 12)] = t60;
        out.c[(26, 14)] = t77;
        out.c[(26, 26)] = t89;
        out.c[(27, 13)] = t70;
        out.c[(27, 27)] = t92;
        out.c[(27, 28)] = t94;
        out.c[(28, 25)] = t95;
        out.c[(28, 27)] = t93;
        out.c[(28, 28)] = t98;
        out.c[(29, 16)] = t56;
        out.c[(29, 18)] = t68;
        out.c[(29, 20)] = t80;
        out.c[(29, 29)] = t82;
        out.c[(29, 32)] = t83;
        out.c[(30, 17)] = t60;
        out.c[(30, 19)] = t76;
        out.c[(30, 30)] = t89;
        out.c[(31, 18)] = t70;
        out.c[(31, 31)] = t92;
        out.c[(31, 32)] = t94;
        out.c[(32, 29)] = t95;
        out.c[(32, 31)] = t93;
        out.c[(32, 32)] = t98;
        out.c[(33, 16)] = t56;
        out.c[(33, 18)] = t68;
        out.c[(33, 20)] = t79;
        out.c[(33, 33)] = t82;
        out.c[(33, 36)] = t83;
        out.c[(34, 17)] = t60;
        out.c[(34, 19)] = t77;
        out.c[(34, 34)] = t89;
        out.c[(35, 18)] = t70;
        out.c[(35, 35)] = t92;
        out.c[(35, 36)] = t94;
        out.c[(36, 33)] = t95;
        out.c[(36, 35)] = t93;
        out.c[(36, 36)] = t98;
        out.c[(37, 0)] = t12;
        out.c[(37, 4)] = t8;
        out.c[(37, 37)] = 2.0 * p[47] + t5;
        out.c[(37, 39)] = t7;
        out.c[(37, 42)] = t11;
        out.c[(37, 45)] = t11;
        out.c[(37, 74)] = t12;
        out.c[(37, 78)] = t9;
        out.c[(38, 1)] = t18;
        out.c[(38, 3)] = t34;
        out.c[(38, 38)] = 2.0 * p[46] + t13;
        out.c[(38, 43)] = t17;
        out.c[(38, 46)] = t17;
        out.c[(38, 75)] = t18;
        out.c[(38, 77)] = t15;
        out.c[(39, 37)] = t7;
        out.c[(39, 39)] = t23;
        out.c[(39, 42)] = t24;
        out.c[(39, 44)] = t26;
        out.c[(39, 45)] = t24;
        out.c[(39, 47)] = t26;
        out.c[(40, 1)] = t15;
        out.c[(40, 3)] = t30;
        out.c[(40, 40)] = 2.0 * p[46] * t29 + t28;
        out.c[(40, 43)] = t32;
        out.c[(40, 46)] = t33;
        out.c[(40, 75)] = t34;
        out.c[(40, 77)] = t30;
        out.c[(41, 0)] = t9;
        out.c[(41, 4)] = t36;
        out.c[(41, 41)] = 2.0 * p[47] * t29 + t35;
        out.c[(41, 42)] = t39;
        out.c[(41, 45)] = t38;
        out.c[(41, 74)] = t8;
        out.c[(41, 78)] = t36;
        out.c[(42, 37)] = t11;
        out.c[(42, 39)] = t24;
        out.c[(42, 41)] = t39;
        out.c[(42, 42)] = t41;
        out.c[(42, 48)] = t42;
        out.c[(42, 50)] = t43;
        out.c[(43, 38)] = t17;
        out.c[(43, 40)] = t32;
        out.c[(43, 43)] = t45;
        out.c[(43, 49)] = t46;
        out.c[(44, 39)] = t26;
        out.c[(44, 44)] = t49;
        out.c[(44, 50)] = t50;
        out.c[(45, 37)] = t11;
        out.c[(45, 39)] = t24;
        out.c[(45, 41)] = t38;
        out.c[(45, 45)] = t41;
        out.c[(45, 53)] = t42;
        out.c[(45, 55)] = t43;
        out.c[(46, 38)] = t17;
        out.c[(46, 40)] = t33;
        out.c[(46, 46)] = t45;
        out.c[(46, 54)] = t46;
        out.c[(47, 39)] = t26;
        out.c[(47, 47)] = t49;
        out.c[(47, 55)] = t50;
        out.c[(48, 42)] = t42;
        out.c[(48, 48)] = t52;
        out.c[(48, 50)] = t54;
        out.c[(48, 58)] = t56;
        out.c[(48, 62)] = t56;
        out.c[(49, 43)] = t46;
        out.c[(49, 49)] = t58;
        out.c[(49, 59)] = t60;
        out.c[(49, 63)] = t60;
        out.c[(50, 42)] = t43;
        out.c[(50, 44)] = t50;
        out.c[(50, 48)] = t54;
        out.c[(50, 50)] = t67;
        out.c[(50, 58)] = t68;
        out.c[(50, 60)] = t70;
        out.c[(50, 62)] = t68;
        out.c[(50, 64)] = t70;
        out.c[(51, 51)] = t75;
        out.c[(51, 59)] = t76;
        out.c[(51, 63)] = t77;
        out.c[(52, 52)] = t78;
        out.c[(52, 58)] = t80;
        out.c[(52, 62)] = t79;
        out.c[(53, 45)] = t42;
        out.c[(53, 53)] = t52;
        out.c[(53, 55)] = t54;
        out.c[(53, 66)] = t56;
        out.c[(53, 70)] = t56;
        out.c[(54, 46)] = t46;
        out.c[(54, 54)] = t58;
        out.c[(54, 67)] = t60;
        out.c[(54, 71)] = t60;
        out.c[(55, 45)] = t43;
        out.c[(55, 47)] = t50;
        out.c[(55, 53)] = t54;
        out.c[(55, 55)] = t67;
        out.c[(55, 66)] = t68;
        out.c[(55, 68)] = t70;
        out.c[(55, 70)] = t68;
        out.c[(55, 72)] = t70;
        out.c[(56, 56)] = t75;
        out.c[(56, 67)] = t76;
        out.c[(56, 71)] = t77;
        out.c[(57, 57)] = t78;
        out.c[(57, 66)] = t80;
        out.c[(57, 70)] = t79;
        out.c[(58, 48)] = t56;
        out.c[(58, 50)] = t68;
        out.c[(58, 52)] = t80;
        out.c[(58, 58)] = t82;
        out.c[(58, 61)] = t83;
        out.c[(59, 49)] = t60;
        out.c[(59, 51)] = t76;
        out.c[(59, 59)] = t89;
        out.c[(60, 50)] = t70;
        out.c[(60, 60)] = t92;
        out.c[(60, 61)] = t94;
        out.c[(61, 58)] = t95;
        out.c[(61, 60)] = t93;
        out.c[(61, 61)] = t98;
        out.c[(62, 48)] = t56;
        out.c[(62, 50)] = t68;
        out.c[(62, 52)] = t79;
        out.c[(62, 62)] = t82;
        out.c[(62, 65)] = t83;
        out.c[(63, 49)] = t60;
        out.c[(63, 51)] = t77;
        out.c[(63, 63)] = t89;
        out.c[(64, 50)] = t70;
        out.c[(64, 64)] = t92;
        out.c[(64, 65)] = t94;
        out.c[(65, 62)] = t95;
        out.c[(65, 64)] = t93;
        out.c[(65, 65)] = t98;
        out.c[(66, 53)] = t56;
        out.c[(66, 55)] = t68;
        out.c[(66, 57)] = t80;
        out.c[(66, 66)] = t82;
        out.c[(66, 69)] = t83;
        out.c[(67, 54)] = t60;
        out.c[(67, 56)] = t76;
        out.c[(67, 67)] = t89;
        out.c[(68, 55)] = t70;
        out.c[(68, 68)] = t92;
        out.c[(68, 69)] = t94;
        out.c[(69, 66)] = t95;
        out.c[(69, 68)] = t93;
        out.c[(69, 69)] = t98;
        out.c[(70, 53)] = t56;
        out.c[(70, 55)] = t68;
        out.c[(70, 57)] = t79;
        out.c[(70, 70)] = t82;
        out.c[(70, 73)] = t83;
        out.c[(71, 54)] = t60;
        out.c[(71, 56)] = t77;
        out.c[(71, 71)] = t89;
        out.c[(72, 55)] = t70;
        out.c[(72, 72)] = t92;
        out.c[(72, 73)] = t94;
        out.c[(73, 70)] = t95;
        out.c[(73, 72)] = t93;
        out.c[(73, 73)] = t98;
        out.c[(74, 37)] = t12;
        out.c[(74, 41)] = t8;
        out.c[(74, 74)] = t6;
        out.c[(74, 76)] = t7;
        out.c[(74, 78)] = t8;
        out.c[(74, 79)] = t11;
        out.c[(74, 82)] = t11;
        out.c[(75, 38)] = t18;
        out.c[(75, 40)] = t34;
        out.c[(75, 75)] = t14;
        out.c[(75, 77)] = t34;
        out.c[(75, 80)] = t17;
        out.c[(75, 83)] = t17;
        out.c[(76, 74)] = t7;
        out.c[(76, 76)] = t23;
        out.c[(76, 79)] = t24;
        out.c[(76, 81)] = t26;
        out.c[(76, 82)] = t24;
        out.c[(76, 84)] = t26;
        out.c[(77, 38)] = t15;
        out.c[(77, 40)] = t30;
        out.c[(77, 75)] = t34;
        out.c[(77, 77)] = t31;
        out.c[(77, 80)] = t32;
        out.c[(77, 83)] = t33;
        out.c[(78, 37)] = t9;
        out.c[(78, 41)] = t36;
        out.c[(78, 74)] = t8;
        out.c[(78, 78)] = t37;
        out.c[(78, 79)] = t39;
        out.c[(78, 82)] = t38;
        out.c[(79, 74)] = t11;
        out.c[(79, 76)] = t24;
        out.c[(79, 78)] = t39;
        out.c[(79, 79)] = t41;
        out.c[(79, 85)] = t42;
        out.c[(79, 87)] = t43;
        out.c[(80, 75)] = t17;
        out.c[(80, 77)] = t32;
        out.c[(80, 80)] = t45;
        out.c[(80, 86)] = t46;
        out.c[(81, 76)] = t26;
        out.c[(81, 81)] = t49;
        out.c[(81, 87)] = t50;
        out.c[(82, 74)] = t11;
        out.c[(82, 76)] = t24;
        out.c[(82, 78)] = t38;
        out.c[(82, 82)] = t41;
        out.c[(82, 90)] = t42;
        out.c[(82, 92)] = t43;
        out.c[(83, 75)] = t17;
        out.c[(83, 77)] = t33;
        out.c[(83, 83)] = t45;
        out.c[(83, 91)] = t46;
        out.c[(84, 76)] = t26;
        out.c[(84, 84)] = t49;
        out.c[(84, 92)] = t50;
        out.c[(85, 79)] = t42;
        out.c[(85, 85)] = t52;
        out.c[(85, 87)] = t54;
        out.c[(85, 95)] = t56;
        out.c[(85, 99)] = t56;
        out.c[(86, 80)] = t46;
        out.c[(86, 86)] = t58;
        out.c[(86, 96)] = t60;
        out.c[(86, 100)] = t60;
        out.c[(87, 79)] = t43;
        out.c[(87, 81)] = t50;
        out.c[(87, 85)] = t54;
        out.c[(87, 87)] = t67;
        out.c[(87, 95)] = t68;
        out.c[(87, 97)] = t70;
        out.c[(87, 99)] = t68;
        out.c[(87, 101)] = t70;
        out.c[(88, 88)] = t75;
        out.c[(88, 96)] = t76;
        out.c[(88, 100)] = t77;
        out.c[(89, 89)] = t78;
        out.c[(89, 95)] = t80;
        out.c[(89, 99)] = t79;
        out.c[(90, 82)] = t42;
        out.c[(90, 90)] = t52;
        out.c[(90, 92)] = t54;
        out.c[(90, 103)] = t56;
        out.c[(90, 107)] = t56;
        out.c[(91, 83)] = t46;
        out.c[(91, 91)] = t58;
        out.c[(91, 104)] = t60;
        out.c[(91, 108)] = t60;
        out.c[(92, 82)] = t43;
        out.c[(92, 84)] = t50;
        out.c[(92, 90)] = t54;
        out.c[(92, 92)] = t67;
        out.c[(92, 103)] = t68;
        out.c[(92, 105)] = t70;
        out.c[(92, 107)] = t68;
        out.c[(92, 109)] = t70;
        out.c[(93, 93)] = t75;
        out.c[(93, 104)] = t76;
        out.c[(93, 108)] = t77;
        out.c[(94, 94)] = t78;
        out.c[(94, 103)] = t80;
        out.c[(94, 107)] = t79;
        out.c[(95, 85)] = t56;
        out.c[(95, 87)] = t68;
        out.c[(95, 89)] = t80;
        out.c[(95, 95)] = t82;
        out.c[(95, 98)] = t83;
        out.c[(96, 86)] = t60;
        out.c[(96, 88)] = t76;
        out.c[(96, 96)] = t89;
        out.c[(97, 87)] = t70;
        out.c[(97, 97)] = t92;
        out.c[(97, 98)] = t94;
        out.c[(98, 95)] = t95;
        out.c[(98, 97)] = t93;
        out.c[(98, 98)] = t98;
        out.c[(99, 85)] = t56;
        out.c[(99, 87)] = t68;
        out.c[(99, 89)] = t79;
        out.c[(99, 99)] = t82;
        out.c[(99, 102)] = t83;
        out.c[(100, 86)] = t60;
        out.c[(100, 88)] = t77;
        out.c[(100, 100)] = t89;
        out.c[(101, 87)] = t70;
        out.c[(101, 101)] = t92;
        out.c[(101, 102)] = t94;
        out.c[(102, 99)] = t95;
        out.c[(102, 101)] = t93;
        out.c[(102, 102)] = t98;
        out.c[(103, 90)] = t56;
        out.c[(103, 92)] = t68;
        out.c[(103, 94)] = t80;
        out.c[(103, 103)] = t82;
        out.c[(103, 106)] = t83;
        out.c[(104, 91)] = t60;
        out.c[(104, 93)] = t76;
        out.c[(104, 104)] = t89;
        out.c[(105, 92)] = t70;
        out.c[(105, 105)] = t92;
        out.c[(105, 106)] = t94;
        out.c[(106, 103)] = t95;
        out.c[(106, 105)] = t93;
        out.c[(106, 106)] = t98;
        out.c[(107, 90)] = t56;
        out.c[(107, 92)] = t68;
        out.c[(107, 94)] = t79;
        out.c[(107, 107)] = t82;
        out.c[(107, 110)] = t83;
        out.c[(108, 91)] = t60;
        out.c[(108, 93)] = t77;
        out.c[(108, 108)] = t89;
        out.c[(109, 92)] = t70;
        out.c[(109, 109)] = t92;
        out.c[(109, 110)] = t94;
        out.c[(110, 107)] = t95;
        out.c[(110, 109)] = t93;
        out.c[(110, 110)] = t98;
        out.k[(0, 0)] = t100;
        out.k[(0, 2)] = t101;
        out.k[(0, 4)] = t103;
        out.k[(0, 5)] = t105;
        out.k[(0, 8)] = t105;
        out.k[(0, 37)] = t106;
        out.k[(0, 41)] = t103;
        out.k[(1, 1)] = t108;
        out.k[(1, 3)] = t109;
        out.k[(1, 6)] = t111;
        out.k[(1, 9)] = t111;
        out.k[(1, 38)] = t112;
        out.k[(1, 40)] = t109;
        out.k[(2, 0)] = t101;
        out.k[(2, 2)] = t115;
        out.k[(2, 5)] = t116;
        out.k[(2, 7)] = t118;
        out.k[(2, 8)] = t116;
        out.k[(2, 10)] = t118;
        out.k[(3, 1)] = t109;
        out.k[(3, 3)] = t121;
        out.k[(3, 6)] = t122;
        out.k[(3, 9)] = t123;
        out.k[(3, 38)] = t124;
        out.k[(3, 40)] = t120;
        out.k[(4, 0)] = t103;
        out.k[(4, 4)] = t128;
        out.k[(4, 5)] = t130;
        out.k[(4, 8)] = t129;
        out.k[(4, 15)] = t132;
        out.k[(4, 20)] = t132;
        out.k[(4, 37)] = t102;
        out.k[(4, 41)] = t127;
        out.k[(5, 0)] = t105;
        out.k[(5, 2)] = t116;
        out.k[(5, 4)] = t130;
        out.k[(5, 5)] = t134;
        out.k[(5, 11)] = t135;
        out.k[(5, 13)] = t136;
        out.k[(6, 1)] = t111;
        out.k[(6, 3)] = t122;
        out.k[(6, 6)] = t138;
        out.k[(6, 12)] = t139;
        out.k[(7, 2)] = t118;
        out.k[(7, 7)] = t141;
        out.k[(7, 13)] = t142;
        out.k[(8, 0)] = t105;
        out.k[(8, 2)] = t116;
        out.k[(8, 4)] = t129;
        out.k[(8, 8)] = t134;
        out.k[(8, 16)] = t135;
        out.k[(8, 18)] = t136;
        out.k[(9, 1)] = t111;
        out.k[(9, 3)] = t123;
        out.k[(9, 9)] = t138;
        out.k[(9, 17)] = t139;
        out.k[(10, 2)] = t118;
        out.k[(10, 10)] = t141;
        out.k[(10, 18)] = t142;
        out.k[(11, 5)] = t135;
        out.k[(11, 11)] = t144;
        out.k[(11, 13)] = t146;
        out.k[(11, 21)] = t148;
        out.k[(11, 25)] = t148;
        out.k[(12, 6)] = t139;
        out.k[(12, 12)] = t150;
        out.k[(12, 22)] = t152;
        out.k[(12, 26)] = t152;
        out.k[(13, 5)] = t136;
        out.k[(13, 7)] = t142;
        out.k[(13, 11)] = t146;
        out.k[(13, 13)] = t156;
        out.k[(13, 21)] = t157;
        out.k[(13, 23)] = t159;
        out.k[(13, 25)] = t157;
        out.k[(13, 27)] = t159;
        out.k[(14, 14)] = t162;
        out.k[(14, 22)] = t163;
        out.k[(14, 26)] = t164;
        out.k[(15, 4)] = t132;
        out.k[(15, 15)] = t167;
        out.k[(15, 21)] = t169;
        out.k[(15, 24)] = t171;
        out.k[(15, 25)] = t168;
        out.k[(15, 28)] = t171;
        out.k[(16, 8)] = t135;
        out.k[(16, 16)] = t144;
        out.k[(16, 18)] = t146;
        out.k[(16, 29)] = t148;
        out.k[(16, 33)] = t148;
        out.k[(17, 9)] = t139;
        out.k[(17, 17)] = t150;
        out.k[(17, 30)] = t152;
        out.k[(17, 34)] = t152;
        out.k[(18, 8)] = t136;
        out.k[(18, 10)] = t142;
        out.k[(18, 16)] = t146;
        out.k[(18, 18)] = t156;
        out.k[(18, 29)] = t157;
        out.k[(18, 31)] = t159;
        out.k[(18, 33)] = t157;
        out.k[(18, 35)] = t159;
        out.k[(19, 19)] = t162;
        out.k[(19, 30)] = t163;
        out.k[(19, 34)] = t164;
        out.k[(20, 4)] = t132;
        out.k[(20, 20)] = t167;
        out.k[(20, 29)] = t169;
        out.k[(20, 32)] = t171;
        out.k[(20, 33)] = t168;
        out.k[(20, 36)] = t171;
        out.k[(21, 11)] = t148;
        out.k[(21, 13)] = t157;
        out.k[(21, 15)] = t169;
        out.k[(21, 21)] = t176;
        out.k[(21, 24)] = t177;
        out.k[(22, 12)] = t152;
        out.k[(22, 14)] = t163;
        out.k[(22, 22)] = t183;
        out.k[(23, 13)] = t159;
        out.k[(23, 23)] = t185;
        out.k[(24, 15)] = t171;
        out.k[(24, 21)] = t186;
        out.k[(24, 24)] = t188;
        out.k[(25, 11)] = t148;
        out.k[(25, 13)] = t157;
        out.k[(25, 15)] = t168;
        out.k[(25, 25)] = t176;
        out.k[(25, 28)] = t177;
        out.k[(26, 12)] = t152;
        out.k[(26, 14)] = t164;
        out.k[(26, 26)] = t183;
        out.k[(27, 13)] = t159;
        out.k[(27, 27)] = t185;
        out.k[(28, 15)] = t171;
        out.k[(28, 25)] = t186;
        out.k[(28, 28)] = t188;
        out.k[(29, 16)] = t148;
        out.k[(29, 18)] = t157;
        out.k[(29, 20)] = t169;
        out.k[(29, 29)] = t176;
        out.k[(29, 32)] = t177;
        out.k[(30, 17)] = t152;
        out.k[(30, 19)] = t163;
        out.k[(30, 30)] = t183;
        out.k[(31, 18)] = t159;
        out.k[(31, 31)] = t185;
        out.k[(32, 20)] = t171;
        out.k[(32, 29)] = t186;
        out.k[(32, 32)] = t188;
        out.k[(33, 16)] = t148;
        out.k[(33, 18)] = t157;
        out.k[(33, 20)] = t168;
        out.k[(33, 33)] = t176;
        out.k[(33, 36)] = t177;
        out.k[(34, 17)] = t152;
        out.k[(34, 19)] = t164;
        out.k[(34, 34)] = t183;
        out.k[(35, 18)] = t159;
        out.k[(35, 35)] = t185;
        out.k[(36, 20)] = t171;
        out.k[(36, 33)] = t186;
        out.k[(36, 36)] = t188;
        out.k[(37, 0)] = t106;
        out.k[(37, 4)] = t102;
        out.k[(37, 37)] = 2.0 * p[45] + t99;
        out.k[(37, 39)] = t101;
        out.k[(37, 42)] = t105;
        out.k[(37, 45)] = t105;
        out.k[(37, 74)] = t106;
        out.k[(37, 78)] = t103;
        out.k[(38, 1)] = t112;
        out.k[(38, 3)] = t124;
        out.k[(38, 38)] = 2.0 * p[44] + t107;
        out.k[(38, 43)] = t111;
        out.k[(38, 46)] = t111;
        out.k[(38, 75)] = t112;
        out.k[(38, 77)] = t109;
        out.k[(39, 37)] = t101;
        out.k[(39, 39)] = t115;
        out.k[(39, 42)] = t116;
        out.k[(39, 44)] = t118;
        out.k[(39, 45)] = t116;
        out.k[(39, 47)] = t118;
        out.k[(40, 1)] = t109;
        out.k[(40, 3)] = t120;
        out.k[(40, 40)] = 2.0 * p[44] * t29 + t119;
        out.k[(40, 43)] = t122;
        out.k[(40, 46)] = t123;
        out.k[(40, 75)] = t124;
        out.k[(40, 77)] = t120;
        out.k[(41, 0)] = t103;
        out.k[(41, 4)] = t127;
        out.k[(41, 41)] = 2.0 * p[45] * t29 + t125 + t126;
        out.k[(41, 42)] = t130;
        out.k[(41, 45)] = t129;
        out.k[(41, 52)] = t132;
        out.k[(41, 57)] = t132;
        out.k[(41, 74)] = t102;
        out.k[(41, 78)] = t127;
        out.k[(42, 37)] = t105;
        out.k[(42, 39)] = t116;
        out.k[(42, 41)] = t130;
        out.k[(42, 42)] = t134;
        out.k[(42, 48)] = t135;
        out.k[(42, 50)] = t136;
        out.k[(43, 38)] = t111;
        out.k[(43, 40)] = t122;
        out.k[(43, 43)] = t138;
        out.k[(43, 49)] = t139;
        out.k[(44, 39)] = t118;
        out.k[(44, 44)] = t141;
        out.k[(44, 50)] = t142;
        out.k[(45, 37)] = t105;
        out.k[(45, 39)] = t116;
        out.k[(45, 41)] = t129;
        out.k[(45, 45)] = t134;
        out.k[(45, 53)] = t135;
        out.k[(45, 55)] = t136;
        out.k[(46, 38)] = t111;
        out.k[(46, 40)] = t123;
        out.k[(46, 46)] = t138;
        out.k[(46, 54)] = t139;
        out.k[(47, 39)] = t118;
        out.k[(47, 47)] = t141;
        out.k[(47, 55)] = t142;
        out.k[(48, 42)] = t135;
        out.k[(48, 48)] = t144;
        out.k[(48, 50)] = t146;
        out.k[(48, 58)] = t148;
        out.k[(48, 62)] = t148;
        out.k[(49, 43)] = t139;
        out.k[(49, 49)] = t150;
        out.k[(49, 59)] = t152;
        out.k[(49, 63)] = t152;
        out.k[(50, 42)] = t136;
        out.k[(50, 44)] = t142;
        out.k[(50, 48)] = t146;
        out.k[(50, 50)] = t156;
        out.k[(50, 58)] = t157;
        out.k[(50, 60)] = t159;
        out.k[(50, 62)] = t157;
        out.k[(50, 64)] = t159;
        out.k[(51, 51)] = t162;
        out.k[(51, 59)] = t163;
        out.k[(51, 63)] = t164;
        out.k[(52, 41)] = t132;
        out.k[(52, 52)] = t167;
        out.k[(52, 58)] = t169;
        out.k[(52, 61)] = t171;
        out.k[(52, 62)] = t168;
        out.k[(52, 65)] = t171;
        out.k[(53, 45)] = t135;
        out.k[(53, 53)] = t144;
        out.k[(53, 55)] = t146;
        out.k[(53, 66)] = t148;
        out.k[(53, 70)] = t148;
        out.k[(54, 46)] = t139;
        out.k[(54, 54)] = t150;
        out.k[(54, 67)] = t152;
        out.k[(54, 71)] = t152;
        out.k[(55, 45)] = t136;
        out.k[(55, 47)] = t142;
        out.k[(55, 53)] = t146;
        out.k[(55, 55)] = t156;
        out.k[(55, 66)] = t157;
        out.k[(55, 68)] = t159;
        out.k[(55, 70)] = t157;
        out.k[(55, 72)] = t159;
        out.k[(56, 56)] = t162;
        out.k[(56, 67)] = t163;
        out.k[(56, 71)] = t164;
        out.k[(57, 41)] = t132;
        out.k[(57, 57)] = t167;
        out.k[(57, 66)] = t169;
        out.k[(57, 69)] = t171;
        out.k[(57, 70)] = t168;
        out.k[(57, 73)] = t171;
        out.k[(58, 48)] = t148;
        out.k[(58, 50)] = t157;
        out.k[(58, 52)] = t169;
        out.k[(58, 58)] = t176;
        out.k[(58, 61)] = t177;
        out.k[(59, 49)] = t152;
        out.k[(59, 51)] = t163;
        out.k[(59, 59)] = t183;
        out.k[(60, 50)] = t159;
        out.k[(60, 60)] = t185;
        out.k[(61, 52)] = t171;
        out.k[(61, 58)] = t186;
        out.k[(61, 61)] = t188;
        out.k[(62, 48)] = t148;
        out.k[(62, 50)] = t157;
        out.k[(62, 52)] = t168;
        out.k[(62, 62)] = t176;
        out.k[(62, 65)] = t177;
        out.k[(63, 49)] = t152;
        out.k[(63, 51)] = t164;
        out.k[(63, 63)] = t183;
        out.k[(64, 50)] = t159;
        out.k[(64, 64)] = t185;
        out.k[(65, 52)] = t171;
        out.k[(65, 62)] = t186;
        out.k[(65, 65)] = t188;
        out.k[(66, 53)] = t148;
        out.k[(66, 55)] = t157;
        out.k[(66, 57)] = t169;
        out.k[(66, 66)] = t176;
        out.k[(66, 69)] = t177;
        out.k[(67, 54)] = t152;
        out.k[(67, 56)] = t163;
        out.k[(67, 67)] = t183;
        out.k[(68, 55)] = t159;
        out.k[(68, 68)] = t185;
        out.k[(69, 57)] = t171;
        out.k[(69, 66)] = t186;
        out.k[(69, 69)] = t188;
        out.k[(70, 53)] = t148;
        out.k[(70, 55)] = t157;
        out.k[(70, 57)] = t168;
        out.k[(70, 70)] = t176;
        out.k[(70, 73)] = t177;
        out.k[(71, 54)] = t152;
        out.k[(71, 56)] = t164;
        out.k[(71, 71)] = t183;
        out.k[(72, 55)] = t159;
        out.k[(72, 72)] = t185;
        out.k[(73, 57)] = t171;
        out.k[(73, 70)] = t186;
        out.k[(73, 73)] = t188;
        out.k[(74, 37)] = t106;
        out.k[(74, 41)] = t102;
        out.k[(74, 74)] = t100;
        out.k[(74, 76)] = t101;
        out.k[(74, 78)] = t102;
        out.k[(74, 79)] = t105;
        out.k[(74, 82)] = t105;
        out.k[(75, 38)] = t112;
        out.k[(75, 40)] = t124;
        out.k[(75, 75)] = t108;
        out.k[(75, 77)] = t124;
        out.k[(75, 80)] = t111;
        out.k[(75, 83)] = t111;
        out.k[(76, 74)] = t101;
        out.k[(76, 76)] = t115;
        out.k[(76, 79)] = t116;
        out.k[(76, 81)] = t118;
        out.k[(76, 82)] = t116;
        out.k[(76, 84)] = t118;
        out.k[(77, 38)] = t109;
        out.k[(77, 40)] = t120;
        out.k[(77, 75)] = t124;
        out.k[(77, 77)] = t121;
        out.k[(77, 80)] = t122;
        out.k[(77, 83)] = t123;
        out.k[(78, 37)] = t103;
        out.k[(78, 41)] = t127;
        out.k[(78, 74)] = t102;
        out.k[(78, 78)] = t128;
        out.k[(78, 79)] = t130;
        out.k[(78, 82)] = t129;
        out.k[(78, 89)] = t132;
        out.k[(78, 94)] = t132;
        out.k[(79, 74)] = t105;
        out.k[(79, 76)] = t116;
        out.k[(79, 78)] = t130;
        out.k[(79, 79)] = t134;
        out.k[(79, 85)] = t135;
        out.k[(79, 87)] = t136;
        out.k[(80, 75)] = t111;
        out.k[(80, 77)] = t122;
        out.k[(80, 80)] = t138;
        out.k[(80, 86)] = t139;
        out.k[(81, 76)] = t118;
        out.k[(81, 81)] = t141;
        out.k[(81, 87)] = t142;
        out.k[(82, 74)] = t105;
        out.k[(82, 76)] = t116;
        out.k[(82, 78)] = t129;
        out.k[(82, 82)] = t134;
        out.k[(82, 90)] = t135;
        out.k[(82, 92)] = t136;
        out.k[(83, 75)] = t111;
        out.k[(83, 77)] = t123;
        out.k[(83, 83)] = t138;
        out.k[(83, 91)] = t139;
        out.k[(84, 76)] = t118;
        out.k[(84, 84)] = t141;
        out.k[(84, 92)] = t142;
        out.k[(85, 79)] = t135;
        out.k[(85, 85)] = t144;
        out.k[(85, 87)] = t146;
        out.k[(85, 95)] = t148;
        out.k[(85, 99)] = t148;
        out.k[(86, 80)] = t139;
        out.k[(86, 86)] = t150;
        out.k[(86, 96)] = t152;
        out.k[(86, 100)] = t152;
        out.k[(87, 79)] = t136;
        out.k[(87, 81)] = t142;
        out.k[(87, 85)] = t146;
        out.k[(87, 87)] = t156;
        out.k[(87, 95)] = t157;
        out.k[(87, 97)] = t159;
        out.k[(87, 99)] = t157;
        out.k[(87, 101)] = t159;
        out.k[(88, 88)] = t162;
        out.k[(88, 96)] = t163;
        out.k[(88, 100)] = t164;
        out.k[(89, 78)] = t132;
        out.k[(89, 89)] = t167;
        out.k[(89, 95)] = t169;
        out.k[(89, 98)] = t171;
        out.k[(89, 99)] = t168;
        out.k[(89, 102)] = t171;
        out.k[(90, 82)] = t135;
        out.k[(90, 90)] = t144;
        out.k[(90, 92)] = t146;
        out.k[(90, 103)] = t148;
        out.k[(90, 107)] = t148;
        out.k[(91, 83)] = t139;
        out.k[(91, 91)] = t150;
        out.k[(91, 104)] = t152;
        out.k[(91, 108)] = t152;
        out.k[(92, 82)] = t136;
        out.k[(92, 84)] = t142;
        out.k[(92, 90)] = t146;
        out.k[(92, 92)] = t156;
        out.k[(92, 103)] = t157;
        out.k[(92, 105)] = t159;
        out.k[(92, 107)] = t157;
        out.k[(92, 109)] = t159;
        out.k[(93, 93)] = t162;
        out.k[(93, 104)] = t163;
        out.k[(93, 108)] = t164;
        out.k[(94, 78)] = t132;
        out.k[(94, 94)] = t167;
        out.k[(94, 103)] = t169;
        out.k[(94, 106)] = t171;
        out.k[(94, 107)] = t168;
        out.k[(94, 110)] = t171;
        out.k[(95, 85)] = t148;
        out.k[(95, 87)] = t157;
        out.k[(95, 89)] = t169;
        out.k[(95, 95)] = t176;
        out.k[(95, 98)] = t177;
        out.k[(96, 86)] = t152;
        out.k[(96, 88)] = t163;
        out.k[(96, 96)] = t183;
        out.k[(97, 87)] = t159;
        out.k[(97, 97)] = t185;
        out.k[(98, 89)] = t171;
        out.k[(98, 95)] = t186;
        out.k[(98, 98)] = t188;
        out.k[(99, 85)] = t148;
        out.k[(99, 87)] = t157;
        out.k[(99, 89)] = t168;
        out.k[(99, 99)] = t176;
        out.k[(99, 102)] = t177;
        out.k[(100, 86)] = t152;
        out.k[(100, 88)] = t164;
        out.k[(100, 100)] = t183;
        out.k[(101, 87)] = t159;
        out.k[(101, 101)] = t185;
        out.k[(102, 89)] = t171;
        out.k[(102, 99)] = t186;
        out.k[(102, 102)] = t188;
        out.k[(103, 90)] = t148;
        out.k[(103, 92)] = t157;
        out.k[(103, 94)] = t169;
        out.k[(103, 103)] = t176;
        out.k[(103, 106)] = t177;
        out.k[(104, 91)] = t152;
        out.k[(104, 93)] = t163;
        out.k[(104, 104)] = t183;
        out.k[(105, 92)] = t159;
        out.k[(105, 105)] = t185;
        out.k[(106, 94)] = t171;
        out.k[(106, 103)] = t186;
        out.k[(106, 106)] = t188;
        out.k[(107, 90)] = t148;
        out.k[(107, 92)] = t157;
        out.k[(107, 94)] = t168;
        out.k[(107, 107)] = t176;
        out.k[(107, 110)] = t177;
        out.k[(108, 91)] = t152;
        out.k[(108, 93)] = t164;
        out.k[(108, 108)] = t183;
        out.k[(109, 92)] = t159;
        out.k[(109, 109)] = t185;
        out.k[(110, 94)] = t171;
        out.k[(110, 107)] = t186;
        out.k[(110, 110)] = t188;
        out.ku[(21, 8)] = t189;
        out.ku[(22, 0)] = t190;
        out.ku[(22, 1)] = t190;
        out.ku[(23, 0)] = t191;
        out.ku[(23, 1)] = t192;
        out.ku[(24, 8)] = t186;
        out.ku[(25, 9)] = t189;
        out.ku[(26, 2)] = t190;
        out.ku[(26, 3)] = t190;
        out.ku[(27, 2)] = t191;
        out.ku[(27, 3)] = t192;
        out.ku[(28, 9)] = t186;
        out.ku[(29, 10)] = t189;
        out.ku[(30, 4)] = t190;
        out.ku[(30, 5)] = t190;
        out.ku[(31, 4)] = t191;
        out.ku[(31, 5)] = t192;
        out.ku[(32, 10)] = t186;
        out.ku[(33, 11)] = t189;
        out.ku[(34, 6)] = t190;
        out.ku[(34, 7)] = t190;
        out.ku[(35, 6)] = t191;
        out.ku[(35, 7)] = t192;
        out.ku[(36, 11)] = t186;
        out.ku[(58, 20)] = t189;
        out.ku[(59, 12)] = t190;
        out.ku[(59, 13)] = t190;
        out.ku[(60, 12)] = t191;
        out.ku[(60, 13)] = t192;
        out.ku[(61, 20)] = t186;
        out.ku[(62, 21)] = t189;
        out.ku[(63, 14)] = t190;
        out.ku[(63, 15)] = t190;
        out.ku[(64, 14)] = t191;
        out.ku[(64, 15)] = t192;
        out.ku[(65, 21)] = t186;
        out.ku[(66, 22)] = t189;
        out.ku[(67, 16)] = t190;
        out.ku[(67, 17)] = t190;
        out.ku[(68, 16)] = t191;
        out.ku[(68, 17)] = t192;
        out.ku[(69, 22)] = t186;
        out.ku[(70, 23)] = t189;
        out.ku[(71, 18)] = t190;
        out.ku[(71, 19)] = t190;
        out.ku[(72, 18)] = t191;
        out.ku[(72, 19)] = t192;
        out.ku[(73, 23)] = t186;
        out.ku[(95, 32)] = t189;
        out.ku[(96, 24)] = t190;
        out.ku[(96, 25)] = t190;
        out.ku[(97, 24)] = t191;
        out.ku[(97, 25)] = t192;
        out.ku[(98, 32)] = t186;
        out.ku[(99, 33)] = t189;
        out.ku[(100, 26)] = t190;
        out.ku[(100, 27)] = t190;
        out.ku[(101, 26)] = t191;
        out.ku[(101, 27)] = t192;
        out.ku[(102, 33)] = t186;
        out.ku[(103, 34)] = t189;
        out.ku[(104, 28)] = t190;
        out.ku[(104, 29)] = t190;
        out.ku[(105, 28)] = t191;
        out.ku[(105, 29)] = t192;
        out.ku[(106, 34)] = t186;
        out.ku[(107, 35)] = t189;
        out.ku[(108, 30)] = t190;
        out.ku[(108, 31)] = t190;
        out.ku[(109, 30)] = t191;
        out.ku[(109, 31)] = t192;
        out.ku[(110, 35)] = t186;
        out.cu[(21, 8)] = t81;
        out.cu[(22, 0)] = t193;
        out.cu[(22, 1)] = t193;
        out.cu[(23, 0)] = t194;
        out.cu[(23, 1)] = t195;
        out.cu[(24, 8)] = t95;
        out.cu[(25, 9)] = t81;
        out.cu[(26, 2)] = t193;
        out.cu[(26, 3)] = t193;
        out.cu[(27, 2)] = t194;
        out.cu[(27, 3)] = t195;
        out.cu[(28, 9)] = t95;
        out.cu[(29, 10)] = t81;
        out.cu[(30, 4)] = t193;
        out.cu[(30, 5)] = t193;
        out.cu[(31, 4)] = t194;
        out.cu[(31, 5)] = t195;
        out.cu[(32, 10)] = t95;
        out.cu[(33, 11)] = t81;
        out.cu[(34, 6)] = t193;
        out.cu[(34, 7)] = t193;
        out.cu[(35, 6)] = t194;
        out.cu[(35, 7)] = t195;
        out.cu[(36, 11)] = t95;
        out.cu[(58, 20)] = t81;
        out.cu[(59, 12)] = t193;
        out.cu[(59, 13)] = t193;
        out.cu[(60, 12)] = t194;
        out.cu[(60, 13)] = t195;
        out.cu[(61, 20)] = t95;
        out.cu[(62, 21)] = t81;
        out.cu[(63, 14)] = t193;
        out.cu[(63, 15)] = t193;
        out.cu[(64, 14)] = t194;
        out.cu[(64, 15)] = t195;
        out.cu[(65, 21)] = t95;
        out.cu[(66, 22)] = t81;
        out.cu[(67, 16)] = t193;
        out.cu[(67, 17)] = t193;
        out.cu[(68, 16)] = t194;
        out.cu[(68, 17)] = t195;
        out.cu[(69, 22)] = t95;
        out.cu[(70, 23)] = t81;
        out.cu[(71, 18)] = t193;
        out.cu[(71, 19)] = t193;
        out.cu[(72, 18)] = t194;
        out.cu[(72, 19)] = t195;
        out.cu[(73, 23)] = t95;
        out.cu[(95, 32)] = t81;
        out.cu[(96, 24)] = t193;
        out.cu[(96, 25)] = t193;
        out.cu[(97, 24)] = t194;
        out.cu[(97, 25)] = t195;
        out.cu[(98, 32)] = t95;
        out.cu[(99, 33)] = t81;
        out.cu[(100, 26)] = t193;
        out.cu[(100, 27)] = t193;
        out.cu[(101, 26)] = t194;
        out.cu[(101, 27)] = t195;
        out.cu[(102, 33)] = t95;
        out.cu[(103, 34)] = t81;
        out.cu[(104, 28)] = t193;
        out.cu[(104, 29)] = t193;
        out.cu[(105, 28)] = t194;
        out.cu[(105, 29)] = t195;
        out.cu[(106, 34)] = t95;
        out.cu[(107, 35)] = t81;
        out.cu[(108, 30)] = t193;
        out.cu[(108, 31)] = t193;
        out.cu[(109, 30)] = t194;
        out.cu[(109, 31)] = t195;
        out.cu[(110, 35)] = t95;
        out.input_positions[0] = t196;
        out.input_positions[1] = t196;
        out.input_positions[2] = t197;
        out.input_positions[3] = t197;
        out.input_positions[4] = t198;
        out.input_positions[5] = t198;
        out.input_positions[6] = t199;
        out.input_positions[7] = t199;
        out.input_positions[8] = t196;
        out.input_positions[9] = t197;
        out.input_positions[10] = t198;
        out.input_positions[11] = t199;
        out.input_positions[12] = t200;
        out.input_positions[13] = t200;
        out.input_positions[14] = t201;
        out.input_positions[15] = t201;
        out.input_positions[16] = t202;
        out.input_positions[17] = t202;
        out.input_positions[18] = t203;
        out.input_positions[19] = t203;
        out.input_positions[20] = t200;
        out.input_positions[21] = t201;
        out.input_positions[22] = t202;
        out.input_positions[23] = t203;
        out.input_positions[24] = t204;
        out.input_positions[25] = t204;
        out.input_positions[26] = t205;
        out.input_positions[27] = t205;
        out.input_positions[28] = t206;
        out.input_positions[29] = t206;
        out.input_positions[30] = t207;
        out.input_positions[31] = t207;
        out.input_positions[32] = t204;
        out.input_positions[33] = t205;
        out.input_positions[34] = t206;
        out.input_positions[35] = t207;
    }
}
pub use part_matrices::matrices;
