// SPDX-License-Identifier: MIT OR Apache-2.0
//! The public Rust API is what the crate root re-exports, plus the public
//! modules `axes` and `rig`; every other module is private, and the
//! `unreachable_pub` and `missing_docs` lints (denied by clippy in CI) keep
//! their items crate-internal and documented. This test fails when the
//! root's surface changes without this list (and the README's "Rust API")
//! changing with it.

use std::collections::BTreeSet;
use std::path::Path;

/// The names the crate root exports, in any order.
const PUBLIC: &[&str] = &[
    "mod axes",
    "mod rig",
    "HUMERUS_AXIS",
    "direction_angles_deg",
    "direction_from_angles_deg",
    "swing_from_hanging",
    "Cell",
    "Error",
    "Interpolation",
    "angle_between",
    "humerothoracic_deg",
    "mirror_sagittal",
    "mirror_sagittal_f64",
    "Axis",
    "EulerSequence",
    "ArmPosture",
    "FastPathReport",
    "ArmPieceReport",
    "ArmPieceFit",
    "Options",
    "OutOfRange",
    "ShoulderPose",
    "ShoulderPoseF64",
    "Side",
    "Solver",
    "Joint",
    "MotionTable",
    "TableError",
    "TableErrorKind",
    "EMBEDDED_TABLE",
    "MAX_TABLE_BYTES",
    "MAX_TABLE_NODES",
];

/// `pub mod x;` and the names of `pub use path::{a, b};` in the root, with
/// the comments and attributes left out.
fn exported(lib: &str) -> BTreeSet<String> {
    let code: String = lib
        .lines()
        .filter(|line| !line.trim_start().starts_with("//") && !line.trim_start().starts_with('#'))
        .collect::<Vec<_>>()
        .join("\n");
    let mut names = BTreeSet::new();
    for statement in code.split(';') {
        let statement = statement.trim();
        if let Some(module) = statement.strip_prefix("pub mod ") {
            names.insert(format!("mod {}", module.trim()));
        } else if let Some(path) = statement.strip_prefix("pub use ") {
            let list = match (path.find('{'), path.rfind('}')) {
                (Some(open), Some(close)) => path[open + 1..close].to_string(),
                _ => path.rsplit("::").next().unwrap_or("").to_string(),
            };
            for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
                names.insert(name.rsplit(" as ").next().unwrap().to_string());
            }
        } else if statement.starts_with("pub ") {
            panic!("the crate root defines a public item itself: {statement}");
        }
    }
    names
}

#[test]
fn the_public_surface_is_the_documented_one() {
    let lib =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lib.rs")).unwrap();
    let got = exported(&lib);
    let expected: BTreeSet<String> = PUBLIC.iter().map(|s| s.to_string()).collect();
    let leaked: Vec<&String> = got.difference(&expected).collect();
    let missing: Vec<&String> = expected.difference(&got).collect();
    assert!(
        leaked.is_empty() && missing.is_empty(),
        "the crate root exports {leaked:?} that the documented API does not have, and lacks {missing:?}"
    );
    // Every other module is private.
    for line in lib.lines() {
        if let Some(module) = line.strip_prefix("mod ") {
            assert!(
                !got.contains(&format!("mod {}", module.trim_end_matches(';'))),
                "{module}"
            );
        }
    }
}
