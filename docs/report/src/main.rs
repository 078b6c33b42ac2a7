// SPDX-License-Identifier: MIT OR Apache-2.0
//! Writes the validation report: docs/REPORT.md and its SVG figures.
//! Usage: cargo run --release --manifest-path docs/report/Cargo.toml [-- OUTPUT_FOLDER]

fn main() {
    let folder = std::env::args()
        .nth(1)
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(".."));
    match shoulder_ik_report::write::write_report(&folder) {
        Ok(_) => println!("wrote {}", folder.join("REPORT.md").display()),
        Err(error) => {
            eprintln!("error: {error}");
            std::process::exit(1);
        }
    }
}
