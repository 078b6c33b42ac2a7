// SPDX-License-Identifier: MIT OR Apache-2.0
//! The tests' stream of sample inputs, written once for every module's
//! tests.

/// Uniform numbers in [0, 1) from a seed (xorshift64): the same stream on
/// every run.
pub(crate) fn unit_stream(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}
