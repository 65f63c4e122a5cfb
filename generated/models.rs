// @generated from models/*.lag by railride's codegen — do not edit
/// Mass on a spring and damper over a moving base (`models/one_dof.lag`).
pub mod one_dof {
    generated!("one_dof.rs");
}
/// Pendulum under gravity (`models/pendulum.lag`).
pub mod pendulum {
    generated!("pendulum.rs");
}
/// Quarter car on a road profile (`models/quarter_car.lag`).
pub mod quarter_car {
    generated!("quarter_car.rs");
}
/// Rajdhani coach, 37 degrees of freedom, on a flexible track with linear creep (`models/rajdhani37.lag`).
pub mod rajdhani37 {
    generated!("rajdhani37.rs");
}
/// Rigid axle on a spring and damper under each of two rails (`models/roll_axle.lag`).
pub mod roll_axle {
    generated!("roll_axle.rs");
}
/// Rake of three Rajdhani coaches with couplers (`models/train3.lag`).
pub mod train3 {
    generated!("train3.rs");
}
/// One wheel axle on primary springs to a fixed frame, with linear creep (`models/wheelset.lag`).
pub mod wheelset {
    generated!("wheelset.rs");
}
/// Every compiled model, sorted by name.
pub static ALL: [&::model_abi::Definition; 7] = [
    &one_dof::DEFINITION,
    &pendulum::DEFINITION,
    &quarter_car::DEFINITION,
    &rajdhani37::DEFINITION,
    &roll_axle::DEFINITION,
    &train3::DEFINITION,
    &wheelset::DEFINITION,
];
