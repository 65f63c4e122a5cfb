//! Wheel–rail contact: what a wheelset's profiles do to its running. The equivalent conicity of
//! EN 15302 from a rolling-radius difference Δr(y) ([`conicity`]) and Hertz's normal contact
//! at a point of known curvatures ([`hertz`]).

pub mod conicity;
pub mod hertz;
