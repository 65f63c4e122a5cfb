//! The tests' random numbers: SplitMix64 (Steele, Lea and Flood 2014), seeded, so that every
//! run of a test draws the same jitter, noise or parameter sample.

#![allow(dead_code)]

/// A seeded SplitMix64 sequence.
pub struct Random(u64);

impl Random {
    pub fn new(seed: u64) -> Random {
        Random(seed)
    }

    /// Uniform in [0, 1), on 53 bits.
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [−0.5, 0.5).
    pub fn centred(&mut self) -> f64 {
        self.uniform() - 0.5
    }

    /// Standard normal, by Box–Muller (the cosine branch).
    pub fn normal(&mut self) -> f64 {
        let (u, w) = (1.0 - self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * w).cos()
    }
}
