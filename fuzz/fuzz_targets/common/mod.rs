// SPDX-License-Identifier: MIT OR Apache-2.0
//! What the fuzz targets share: their solvers, built once per process.

use shoulder_ik::{Interpolation, OutOfRange, Options, Side, Solver};
use std::sync::OnceLock;

/// A solver for every interpolation, side and out-of-range rule (12), for
/// a target to pick from by an input byte.
pub fn solvers() -> &'static [Solver] {
    static SOLVERS: OnceLock<Vec<Solver>> = OnceLock::new();
    SOLVERS.get_or_init(|| {
        let mut all = Vec::new();
        for interpolation in Interpolation::ALL {
            for side in [Side::Right, Side::Left] {
                for out_of_range in [OutOfRange::Clamp, OutOfRange::Reject] {
                    all.push(Solver::new(Options { interpolation, side, out_of_range }).unwrap());
                }
            }
        }
        all
    })
}

/// The solver an input byte picks.
pub fn solver(byte: u8) -> &'static Solver {
    let all = solvers();
    &all[usize::from(byte) % all.len()]
}
