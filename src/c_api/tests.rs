// SPDX-License-Identifier: MIT OR Apache-2.0
//! The ABI guard: a description of the C ABI (function prototypes, struct
//! layouts, status and option values) is committed in abi/shoulder_ik.abi
//! with the version it belongs to. This test fails when the ABI differs from
//! the record while the version is unchanged, when a change within one major
//! version removes or alters anything (only additions are allowed), and
//! until the record is rewritten after a version bump:
//! `SIK_UPDATE_ABI=1 cargo test --lib abi`.
//!
//! "Major version" means the number whose change marks a breaking change:
//! the major version from 1.0 on, and the minor version while the major is 0
//! (0.2 may break 0.1, as Cargo reads versions).

use super::rig::{SikBone, SikRigDesc, SikRigInput, SikRigOutput};
use super::status::SikStatus;
use super::types::{SikJointAngles, SikOptions, SikQuat, SikShoulderPose, SikVec3};
use std::mem::{align_of, offset_of, size_of};
use std::path::Path;

/// The header without its comments, one space between tokens.
fn header_tokens(header: &str) -> String {
    let mut text = String::new();
    let mut rest = header;
    while let Some(start) = rest.find("/*") {
        text.push_str(&rest[..start]);
        rest = rest[start..]
            .find("*/")
            .map_or("", |end| &rest[start + end + 2..]);
    }
    text.push_str(rest);
    text.lines()
        .map(|line| line.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

fn describe() -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let header = std::fs::read_to_string(root.join("include/shoulder_ik.h")).unwrap();
    let code = header_tokens(&header);
    let mut lines = vec![format!("version {}", env!("CARGO_PKG_VERSION"))];
    let squash = |s: &str| s.split_whitespace().collect::<Vec<_>>().join(" ");
    for line in code.lines() {
        let line = line.trim();
        if let Some(define) = line.strip_prefix("#define SIK_") {
            lines.push(format!("constant SIK_{}", squash(define)));
        } else if line.starts_with("SIK_") && line.contains(" = ") {
            lines.push(format!("status {}", squash(line.trim_end_matches(','))));
        }
    }
    // Structs: every field in order.
    let mut rest = code.as_str();
    while let Some(start) = rest.find("typedef struct ") {
        let after = &rest[start..];
        let end = after.find(';').unwrap();
        let declaration = &after[..end];
        if let (Some(open), Some(close)) = (declaration.find('{'), after.find('}')) {
            let name = squash(&declaration["typedef struct ".len()..open]);
            let fields = squash(&after[open + 1..close]);
            lines.push(format!("struct {name} {{ {fields} }}"));
            rest = &after[close..];
        } else {
            lines.push(format!("opaque {}", squash(declaration)));
            rest = &after[end..];
        }
    }
    // Functions: every prototype inside the extern "C" block.
    let body = code.split("extern \"C\" {").nth(1).unwrap_or("");
    let body: String = body
        .split('}')
        .next()
        .unwrap_or("")
        .lines()
        .filter(|line| !line.trim_start().starts_with('#'))
        .collect::<Vec<_>>()
        .join("\n");
    for prototype in body.split(';').map(squash).filter(|p| p.contains("sik_")) {
        lines.push(format!("function {prototype}"));
    }
    // Layouts as the Rust side compiles them.
    macro_rules! layout {
        ($t:ty, $($field:ident),+) => {
            lines.push(format!(
                "layout {} size {} align {}{}",
                stringify!($t),
                size_of::<$t>(),
                align_of::<$t>(),
                [$(format!(" {}@{}", stringify!($field), offset_of!($t, $field))),+].concat()
            ));
        };
    }
    layout!(SikQuat, x, y, z, w);
    layout!(SikVec3, x, y, z);
    layout!(SikShoulderPose, sc, ac, gh);
    layout!(SikOptions, struct_size, interpolation, side, out_of_range);
    layout!(SikJointAngles, sc, ac, gh);
    layout!(SikBone, rotation, position);
    layout!(
        SikRigDesc,
        struct_size,
        axes,
        flags,
        up,
        forward,
        thorax,
        clavicle,
        scapula,
        upper_arm,
        elbow
    );
    layout!(SikRigInput, thorax, upper_arm, clavicle_local, weight);
    layout!(SikRigOutput, clavicle_local, scapula_local, upper_arm_local);
    lines.push(format!("layout SikStatus size {}", size_of::<SikStatus>()));
    lines.join("\n") + "\n"
}

#[test]
fn the_abi_matches_its_record_or_the_version_moved() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let path = root.join("abi/shoulder_ik.abi");
    let current = describe();
    if std::env::var_os("SIK_UPDATE_ABI").is_some() {
        std::fs::write(&path, &current).unwrap();
    }
    let recorded = std::fs::read_to_string(&path).expect("abi/shoulder_ik.abi");
    if current == recorded {
        return;
    }
    let version = |text: &str| text.lines().next().unwrap_or("").to_string();
    let major = |v: &str| {
        let parts: Vec<&str> = v.trim_start_matches("version ").split('.').collect();
        match parts.as_slice() {
            ["0", minor, ..] => format!("0.{minor}"),
            [major, ..] => major.to_string(),
            [] => String::new(),
        }
    };
    let (now, then) = (version(&current), version(&recorded));
    let removed: Vec<&str> = recorded
        .lines()
        .skip(1)
        .filter(|line| !current.lines().any(|l| l == *line))
        .collect();
    let added: Vec<&str> = current
        .lines()
        .skip(1)
        .filter(|line| !recorded.lines().any(|l| l == *line))
        .collect();
    assert_ne!(
        now,
        then,
        "the C ABI changed without a version bump.\nremoved or changed:\n{}\nadded:\n{}",
        removed.join("\n"),
        added.join("\n")
    );
    assert!(
        removed.is_empty() || major(&now) != major(&then),
        "within major version {} the ABI is append-only, but these changed or went away:\n{}",
        major(&now),
        removed.join("\n")
    );
    panic!(
        "the version moved from {then} to {now}: record the new ABI with \
         `SIK_UPDATE_ABI=1 cargo test --lib abi` and commit abi/shoulder_ik.abi"
    );
}
