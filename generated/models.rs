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
/// Rajdhani coach with a flexible car body (first and second vertical bending), 39 degrees of freedom (`models/rajdhani37_flex.lag`).
pub mod rajdhani37_flex {
    generated!("rajdhani37_flex.rs");
}
/// Rigid axle on a spring and damper under each of two rails (`models/roll_axle.lag`).
pub mod roll_axle {
    generated!("roll_axle.rs");
}
/// Rake of three Rajdhani coaches with couplers (`models/train3.lag`).
pub mod train3 {
    generated!("train3.rs");
}
/// Free–free uniform beam on soft springs, its energies integrated along it (validation model) (`models/uniform_beam.lag`).
pub mod uniform_beam {
    generated!("uniform_beam.rs");
}
/// One wheel axle on primary springs to a fixed frame, with linear creep (`models/wheelset.lag`).
pub mod wheelset {
    generated!("wheelset.rs");
}
/// Every compiled model, sorted by name.
pub static ALL: [&::model_abi::Definition; 9] = [
    &one_dof::DEFINITION,
    &pendulum::DEFINITION,
    &quarter_car::DEFINITION,
    &rajdhani37::DEFINITION,
    &rajdhani37_flex::DEFINITION,
    &roll_axle::DEFINITION,
    &train3::DEFINITION,
    &uniform_beam::DEFINITION,
    &wheelset::DEFINITION,
];
