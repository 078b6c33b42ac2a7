// SPDX-License-Identifier: MIT OR Apache-2.0
//! Helpers shared by the integration tests.

// Each test crate compiles this module for itself and calls part of it.
#![allow(dead_code)]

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

/// Tables of other shapes than the shipped one, by name: uneven
/// elevations, two planes 90° apart, planes beyond the frontal and
/// sagittal ones.
pub fn other_tables() -> Vec<(&'static str, String)> {
    let uneven = |e: f64| match e as i64 {
        35 => 34.0,
        50 => 47.0,
        90 => 88.0,
        100 => 101.0,
        other => other as f64,
    };
    vec![
        (
            "uneven elevations",
            variant_table(
                |_, e| [30.0, 35.0, 50.0, 70.0, 90.0, 100.0, 120.0].contains(&e),
                |p, e| (p, uneven(e)),
            ),
        ),
        (
            "planes 0 and 90",
            variant_table(|p, _| p != 40.0, |p, e| (p, e)),
        ),
        (
            "planes -20, 40, 110",
            variant_table(
                |_, _| true,
                |p, e| {
                    (
                        if p == 0.0 {
                            -20.0
                        } else if p == 90.0 {
                            110.0
                        } else {
                            p
                        },
                        e,
                    )
                },
            ),
        ),
    ]
}
