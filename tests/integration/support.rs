//! What the integration tests share: running the program as a user does, the shared data
//! beside the checkout, seeded random numbers, the central difference of the derivative tests, and trains assembled from one coach's matrices.

pub mod cli;
pub mod data;
pub mod derivative;
pub mod random;
pub mod train;
