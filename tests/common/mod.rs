// SPDX-License-Identifier: MIT OR Apache-2.0
//! Helpers shared by the integration tests.

/// A variant of the shipped table: rows kept where `keep(plane, elevation)`,
/// their knots relabelled by `relabel`.
pub fn variant_table(
    keep: impl Fn(f64, f64) -> bool,
    relabel: impl Fn(f64, f64) -> (f64, f64),
) -> String {
    let mut text = String::new();
    for line in shoulder_ik::EMBEDDED_TABLE.lines() {
        let fields: Vec<&str> = line.split(',').collect();
        match (
            fields.first().and_then(|f| f.parse::<f64>().ok()),
            fields.get(1).and_then(|f| f.parse::<f64>().ok()),
        ) {
            (Some(plane), Some(elevation)) => {
                if keep(plane, elevation) {
                    let (plane, elevation) = relabel(plane, elevation);
                    text.push_str(&format!("{plane},{elevation},{}\n", fields[2..].join(",")));
                }
            }
            _ => {
                text.push_str(line);
                text.push('\n');
            }
        }
    }
    text
}
