// SPDX-License-Identifier: MIT OR Apache-2.0
//! Prints how well the fast paths fit the exact method, each solver's
//! memory, and arm mode's worst-fitting pieces (where they lie, their
//! polynomials' degrees, their errors):
//! `cargo run --release --example fit_report [-- --worst N] [-- TABLE.csv]`.
use shoulder_ik::{ArmPieceReport, Interpolation, Options, Solver};

fn main() {
    let mut worst = 8;
    let mut table = None;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--worst" => {
                worst = args
                    .next()
                    .and_then(|n| n.parse().ok())
                    .unwrap_or_else(|| usage("--worst needs a count"))
            }
            "-h" | "--help" => usage(""),
            path => table = Some(path.to_string()),
        }
    }
    let text = table.map(|path| {
        std::fs::read_to_string(&path).unwrap_or_else(|e| usage(&format!("{path}: {e}")))
    });
    for interpolation in Interpolation::ALL {
        let options = Options {
            interpolation,
            ..Options::default()
        };
        let solver = match &text {
            Some(text) => Solver::from_table_text(text, options),
            None => Solver::new(options),
        }
        .unwrap_or_else(|e| usage(&e.to_string()));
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
        print_worst_pieces(&solver.arm_piece_reports(), worst);
    }
}

/// The pieces left to the reference first, then the fitted ones by their
/// girdle error, worst first.
fn print_worst_pieces(pieces: &[ArmPieceReport], count: usize) {
    let mut order: Vec<&ArmPieceReport> = pieces.iter().collect();
    let error = |piece: &ArmPieceReport| piece.fit.map_or(f64::INFINITY, |f| f.girdle_error_rad);
    order.sort_by(|a, b| error(b).total_cmp(&error(a)));
    println!(
        "  {:>13} {:>15}  {:<20} {:<9}  {:>7} {:>7} {:>7}  {:>9} {:>9}  {:>6}",
        "elevation",
        "plane",
        "band",
        "sector",
        "stage 1",
        "girdle",
        "twist",
        "girdle",
        "twist",
        "groups"
    );
    for piece in order.into_iter().take(count) {
        let [e0, e1] = piece.elevation_deg;
        let [p0, p1] = piece.plane_deg;
        let place = format!(
            "  {:>13} {:>15}  {:<20} {:<9}",
            format!("{e0:.1}-{e1:.1}"),
            format!("{p0:.1}-{p1:.1}"),
            piece.band,
            piece.sector
        );
        match piece.fit {
            Some(fit) => {
                let degrees = |(e, p): (usize, usize)| format!("({e},{p})");
                println!(
                    "{place}  {:>7} {:>7} {:>7}  {:>9.2e} {:>9.2e}  {:>6}",
                    degrees(fit.nominal_degrees),
                    degrees(fit.girdle_degrees),
                    degrees(fit.twist_degrees),
                    fit.girdle_error_rad,
                    fit.twist_error_rad,
                    fit.coefficient_groups
                )
            }
            None => println!("{place}  no fit: the reference inversion answers"),
        }
    }
}

fn usage(problem: &str) -> ! {
    if !problem.is_empty() {
        eprintln!("fit_report: {problem}");
    }
    eprintln!("usage: fit_report [--worst N] [TABLE.csv]  (the embedded table by default)");
    std::process::exit(if problem.is_empty() { 0 } else { 2 })
}
