// SPDX-License-Identifier: MIT OR Apache-2.0
//! The committed conformance vectors are what the generator writes: a change
//! of behaviour (or of the generator) shows as a diff of
//! `conformance/vectors.csv`. Regenerate with
//! `cargo run --release --example conformance_vectors`.
#[path = "../conformance/generate.rs"]
mod generate;

/// Two fields agree: the same text, or numbers within 1e-6 (relative above
/// 1). The exact methods round differently in the last float digit between
/// optimisation levels (the committed file is a release build's; this test
/// runs at the test profile's), far below any case's tolerance (1e-5 rad at
/// the least).
fn same_field(committed: &str, generated: &str) -> bool {
    if committed == generated {
        return true;
    }
    match (committed.parse::<f64>(), generated.parse::<f64>()) {
        (Ok(a), Ok(b)) => (a - b).abs() <= 1e-6 * a.abs().max(1.0),
        _ => false,
    }
}

#[test]
fn the_committed_vectors_are_the_generators() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/conformance/vectors.csv");
    let committed = std::fs::read_to_string(path).expect("conformance/vectors.csv");
    let generated = generate::vectors();
    let regenerate = "run `cargo run --release --example conformance_vectors`";
    assert_eq!(
        committed.lines().count(),
        generated.lines().count(),
        "conformance/vectors.csv has another number of lines than the generator writes; {regenerate}"
    );
    for (number, (a, b)) in committed.lines().zip(generated.lines()).enumerate() {
        let (fa, fb): (Vec<&str>, Vec<&str>) = (a.split(',').collect(), b.split(',').collect());
        assert!(
            fa.len() == fb.len() && fa.iter().zip(&fb).all(|(x, y)| same_field(x, y)),
            "conformance/vectors.csv line {} differs from the generator's:\n  {a}\n  {b}\n{regenerate}",
            number + 1
        );
    }
    let cases = committed.lines().filter(|l| !l.starts_with('#')).count() - 1;
    assert!(cases > 2000, "{cases} cases");
    println!("{cases} conformance cases, as generated");
}

/// Every line parses: its counts match its fields, statuses are the C API's,
/// failures have no outputs, tolerances are positive.
#[test]
fn every_case_is_well_formed() {
    let text = generate::vectors();
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    assert_eq!(lines.next(), Some("shoulder-ik-conformance,1"));
    for line in lines {
        let fields: Vec<&str> = line.split(',').collect();
        let inputs: usize = fields[4].parse().unwrap();
        let status: i32 = fields[5 + inputs].parse().unwrap();
        let outputs: usize = fields[6 + inputs].parse().unwrap();
        assert_eq!(fields.len(), 8 + inputs + outputs, "{line}");
        assert!((0..=9).contains(&status), "{line}");
        assert_eq!(status == 0, outputs > 0, "{line}");
        let tolerance: f64 = fields[7 + inputs + outputs].parse().unwrap();
        assert!(tolerance > 0.0 && tolerance < 1e-2, "{line}");
        for field in &fields[5..5 + inputs] {
            let v = match *field {
                "nan" | "inf" | "-inf" => Ok(0.0),
                number => number.parse::<f32>().map_err(|_| ()),
            };
            assert!(v.is_ok(), "{line}: {field}");
        }
    }
}
