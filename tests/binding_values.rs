// SPDX-License-Identifier: MIT OR Apache-2.0
//! The bindings keep their own copies of the C API's values (C# must, C++
//! names the header's macros): this test holds every copy to the generated
//! header, so that a value added or changed in Rust cannot be missed in the
//! bindings.

use std::collections::BTreeMap;
use std::path::Path;

fn read(path: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

/// Every `#define SIK_NAME value` and `SIK_NAME = value` of the header.
fn header_values() -> BTreeMap<String, i64> {
    let mut values = BTreeMap::new();
    for line in read("include/shoulder_ik.h").lines() {
        let line = line.trim().trim_end_matches(',');
        let (name, value) = if let Some(rest) = line.strip_prefix("#define ") {
            match rest.split_once(' ') {
                Some(pair) => pair,
                None => continue,
            }
        } else if let Some((name, value)) = line.split_once(" = ") {
            (name, value)
        } else {
            continue;
        };
        if let (true, Ok(value)) = (name.starts_with("SIK_"), value.trim().parse::<i64>()) {
            values.insert(name.to_string(), value);
        }
    }
    values
}

/// `SeedSquad` → `SEED_SQUAD`, `C1Squad` → `C1_SQUAD`.
fn screaming(camel: &str) -> String {
    let mut out = String::new();
    for (index, c) in camel.chars().enumerate() {
        if c.is_ascii_uppercase() && index > 0 {
            out.push('_');
        }
        out.push(c.to_ascii_uppercase());
    }
    out
}

/// The members of a C# enum `public enum NAME : TYPE { A = 0, B = 1 }`.
fn csharp_enum(source: &str, name: &str) -> Vec<(String, i64)> {
    enum_members(source, &format!("public enum {name} "))
}

/// The `Member = value` pairs of the enum whose declaration starts `declaration`.
fn enum_members(source: &str, declaration: &str) -> Vec<(String, i64)> {
    let start = source
        .find(declaration)
        .unwrap_or_else(|| panic!("enum {declaration} not found"));
    let body = &source[start..];
    let body = &body[body.find('{').unwrap() + 1..body.find('}').unwrap()];
    body.split(',')
        .filter_map(|member| {
            let (member, value) = member.split_once('=')?;
            Some((member.trim().to_string(), value.trim().parse().unwrap()))
        })
        .collect()
}

#[test]
fn csharp_values_equal_the_header() {
    let header = header_values();
    let csharp = read("bindings/csharp/Runtime/ShoulderIk.cs");
    let mut compared = 0;
    for (enum_name, prefix) in [
        ("Interpolation", "SIK_INTERPOLATION_"),
        ("Side", "SIK_SIDE_"),
        ("OutOfRange", "SIK_OUT_OF_RANGE_"),
        ("AxesKind", "SIK_AXES_"),
        ("Status", "SIK_ERROR_"),
    ] {
        let members = csharp_enum(&csharp, enum_name);
        let in_header: Vec<(&String, &i64)> = header
            .iter()
            .filter(|(name, _)| name.starts_with(prefix))
            .collect();
        let extra = usize::from(enum_name == "Status"); // SIK_OK has no SIK_ERROR_ prefix
        assert_eq!(
            members.len(),
            in_header.len() + extra,
            "C# {enum_name} has {members:?}, the header {in_header:?}"
        );
        for (member, value) in members {
            let c_name = if enum_name == "Status" && member == "Ok" {
                "SIK_OK".to_string()
            } else {
                format!("{prefix}{}", screaming(&member))
            };
            assert_eq!(
                header.get(&c_name),
                Some(&value),
                "C# {enum_name}.{member} = {value}, header {c_name}"
            );
            compared += 1;
        }
    }
    println!("{compared} C# values equal the header's");
}

#[test]
fn cpp_wrapper_names_only_header_values() {
    let header = header_values();
    let wrapper = read("include/shoulder_ik.hpp");
    let mut named = 0;
    for token in wrapper.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')) {
        let is_value = token.starts_with("SIK_INTERPOLATION_")
            || token.starts_with("SIK_SIDE_")
            || token.starts_with("SIK_OUT_OF_RANGE_")
            || token.starts_with("SIK_AXES_")
            || token.starts_with("SIK_RIG_")
            || token.starts_with("SIK_ERROR_");
        if is_value {
            assert!(header.contains_key(token), "the C++ wrapper names {token}");
            named += 1;
        }
    }
    // Every option and axes value of the header has its C++ enumerator.
    for name in header.keys() {
        let option = [
            "SIK_INTERPOLATION_",
            "SIK_SIDE_",
            "SIK_OUT_OF_RANGE_",
            "SIK_AXES_",
        ]
        .iter()
        .any(|prefix| name.starts_with(prefix));
        if option {
            assert!(
                wrapper.contains(&format!("= {name},")) || wrapper.contains(&format!("= {name} ")),
                "no C++ enumerator for {name}"
            );
        }
    }
    assert!(named >= 11, "{named}");
}

/// The engine packages name the library's files themselves: the Unreal rules
/// stage the Linux library under its SONAME (what build.rs gives it), the
/// Unity package's import settings exist for each staged binary.
#[test]
fn engine_packages_name_the_library_as_it_is_built() {
    let (major, minor) = (
        env!("CARGO_PKG_VERSION_MAJOR"),
        env!("CARGO_PKG_VERSION_MINOR"),
    );
    let soname = if major == "0" {
        format!("libshoulder_ik.so.0.{minor}")
    } else {
        format!("libshoulder_ik.so.{major}")
    };
    let rules = read("bindings/unreal/ShoulderIk/Source/ShoulderIk/ShoulderIk.Build.cs");
    assert!(
        rules.contains(&format!("LinuxSoname = \"{soname}\"")),
        "ShoulderIk.Build.cs must stage the Linux library as {soname}"
    );
    for (meta, platform, cpu) in [
        (
            "Windows/x86_64/shoulder_ik.dll.meta",
            "Standalone: Win64",
            "x86_64",
        ),
        (
            "Linux/x86_64/libshoulder_ik.so.meta",
            "Standalone: Linux64",
            "x86_64",
        ),
        (
            "Linux/arm64/libshoulder_ik.so.meta",
            "Standalone: Linux64",
            "ARM64",
        ),
    ] {
        let text = read(&format!("bindings/csharp/Runtime/Plugins/{meta}"));
        let enabled = format!(
            "{platform}\n    second:\n      enabled: 1\n      settings:\n        CPU: {cpu}\n"
        );
        assert!(
            text.contains(&enabled),
            "{meta}: {platform} with CPU {cpu} enabled"
        );
        assert_eq!(
            text.matches("enabled: 1").count(),
            if cpu == "ARM64" { 1 } else { 2 },
            "{meta}: only its player (and the editor of its OS) load it"
        );
    }
}

/// The Unreal node's interpolation enum (cast to the C value) holds the
/// header's values.
#[test]
fn unreal_enum_equals_the_header() {
    let header = header_values();
    let node = read("bindings/unreal/ShoulderIk/Source/ShoulderIk/Public/AnimNode_ShoulderIk.h");
    let members = enum_members(&node, "enum class EShoulderIkInterpolation ");
    let in_header = header
        .keys()
        .filter(|name| name.starts_with("SIK_INTERPOLATION_"))
        .count();
    assert_eq!(members.len(), in_header, "{members:?}");
    for (member, value) in members {
        let c_name = format!("SIK_INTERPOLATION_{}", screaming(&member));
        assert_eq!(
            header.get(&c_name),
            Some(&value),
            "{member} = {value}, header {c_name}"
        );
    }
}
