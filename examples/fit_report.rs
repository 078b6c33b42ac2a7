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
            "{interpolation:?}: paper mode {} cells, worst fit {:.2e} rad, {} evaluated exactly; arm mode {} pieces, worst fit {:.2e} rad, {} left to the reference; solver heap {} bytes",
            fast.paper_cells,
            fast.paper_worst_error_rad,
            fast.paper_exact_cells,
            fast.arm_pieces,
            fast.arm_worst_error_rad,
            fast.arm_exact_pieces,
            solver.heap_bytes()
        );
    }
}
