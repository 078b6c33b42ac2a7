// SPDX-License-Identifier: MIT OR Apache-2.0
//! Prints how well the fast path's cell polynomials fit the exact method,
//! and each solver's memory: `cargo run --release --example fit_report`.
use shoulder_ik::{Interpolation, Options, Solver};
fn main() {
    for interpolation in Interpolation::ALL {
        let solver = Solver::new(Options {
            interpolation,
            ..Options::default()
        })
        .unwrap();
        let fast = solver.fast_path_report();
        println!(
            "{interpolation:?}: worst fit error {:.2e} rad, {} cells evaluated exactly, solver heap {} bytes",
            fast.paper_worst_error_rad,
            fast.paper_exact_cells,
            solver.heap_bytes()
        );
    }
}
