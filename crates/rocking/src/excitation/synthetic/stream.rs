//! The uniform numbers under the synthetic motions: ChaCha20 (`rand_chacha::ChaCha20Rng`,
//! 20 rounds), keyed by the seed as the parent module's *Reproducibility* section says.
//!
//! ChaCha20 is a fixed function of its key (RFC 8439), and `rand_chacha` documents its
//! output as value-stable, so the stream of a seed does not depend on the crate's version
//! (the integration test `tests/synthetic.rs` checks it against an independent
//! implementation and the RFC's test vector).

use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha20Rng;

/// Uniform numbers v ∈ [−1, 1) with 53 random bits, from the ChaCha20 stream of a seed.
pub(super) struct Uniforms {
    rng: ChaCha20Rng,
}

impl Uniforms {
    /// The stream keyed with the 32-byte seed whose first 8 bytes are `seed` in
    /// little-endian order and whose other bytes are zero (`from_seed`, not
    /// `seed_from_u64`).
    pub(super) fn new(seed: u64) -> Self {
        let mut key = [0u8; 32];
        key[..8].copy_from_slice(&seed.to_le_bytes());
        Uniforms {
            rng: ChaCha20Rng::from_seed(key),
        }
    }

    /// The next v = 2·(w ≫ 11)·2⁻⁵³ − 1 from the next 64-bit word w (two 32-bit output
    /// words, the first as the low half).
    pub(super) fn next(&mut self) -> f64 {
        2.0 * ((self.rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)) - 1.0
    }
}
