// SPDX-License-Identifier: MIT OR Apache-2.0
//! Writes the conformance vectors: `cargo run --release --example
//! conformance_vectors [-- FILE]` (default `conformance/vectors.csv`).
#[path = "../conformance/generate.rs"]
mod generate;

fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| {
        concat!(env!("CARGO_MANIFEST_DIR"), "/conformance/vectors.csv").to_string()
    });
    let text = generate::vectors();
    if let Err(error) = std::fs::write(&path, &text) {
        eprintln!("error: cannot write {path}: {error}");
        std::process::exit(1);
    }
    println!(
        "wrote {path}: {} lines, {} bytes",
        text.lines().count(),
        text.len()
    );
}
