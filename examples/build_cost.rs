// SPDX-License-Identifier: MIT OR Apache-2.0
//! What building a solver costs per table size (README, "Limits"): for
//! synthetic tables of planes × elevations, smooth (joint angles linear in
//! the knots) and rough (the same with ±5° of noise at every node), the
//! build time, the solver's heap, arm mode's baked pieces (and how many the
//! reference inversion answers), and the mean time of a direction call.
//!
//! `cargo run --release --example build_cost [-- PLANESxELEVATIONS ...]`
use shoulder_ik::{direction_from_angles_deg, Options, Solver, MAX_TABLE_NODES};
use std::time::Instant;

#[path = "../benches/synthetic_table.rs"]
mod synthetic_table;
use synthetic_table::table;

fn main() {
    let sizes: Vec<(usize, usize)> = match std::env::args().skip(1).collect::<Vec<_>>() {
        args if !args.is_empty() => args
            .iter()
            .filter_map(|a| {
                let (p, e) = a.split_once('x')?;
                Some((p.parse().ok()?, e.parse().ok()?))
            })
            .collect(),
        _ => vec![(3, 19), (8, 8), (16, 16), (16, 32), (22, 22)],
    };
    println!("node limit: {MAX_TABLE_NODES}");
    for (planes, elevations) in sizes {
        for rough in [false, true] {
            let text = table(planes, elevations, rough);
            let start = Instant::now();
            let solver = match Solver::from_table_text(&text, Options::default()) {
                Ok(solver) => solver,
                Err(error) => {
                    println!("{planes}x{elevations}: {error}");
                    break;
                }
            };
            let build_ms = start.elapsed().as_secs_f64() * 1e3;
            let report = solver.fast_path_report();
            let calls = 2000;
            let start = Instant::now();
            for i in 0..calls {
                let d = direction_from_angles_deg(
                    (i as f64 * 0.09) % 180.0,
                    (i as f64 * 7.3) % 360.0 - 180.0,
                );
                std::hint::black_box(solver.evaluate_direction(d.as_vec3()).unwrap());
            }
            let call_us = start.elapsed().as_secs_f64() * 1e6 / calls as f64;
            println!(
                "{planes:>2} x {elevations:>2} {:6}: build {build_ms:6.0} ms, heap {:5} KiB, arm pieces {:5} ({:4} by the reference), direction call {call_us:7.2} us",
                if rough { "rough" } else { "smooth" },
                solver.heap_bytes() / 1024,
                report.arm_pieces,
                report.arm_exact_pieces
            );
        }
    }
}
