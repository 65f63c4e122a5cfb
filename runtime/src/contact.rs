//! Wheel–rail contact: what a wheelset's profiles do to its running. Today the equivalent
//! conicity of EN 15302 from a rolling-radius difference Δr(y) ([`conicity`]).

pub mod conicity;
