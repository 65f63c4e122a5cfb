//! What the integration tests share: running the program as a user does, seeded random
//! numbers, and trains assembled from one coach's matrices.

pub mod cli;
pub mod random;
pub mod train;
